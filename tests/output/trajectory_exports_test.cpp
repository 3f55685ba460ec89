// The exports of several methods at once (plan --methods, the window's Export of every shown
// method): the long-format CSV row for row the single-method CSVs with the method in front, the
// JSON each method's own JSON, and the metadata header read back as it was written.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/file_io.h"
#include "common/version.h"
#include "io/export_meta.h"
#include "io/trajectory_file.h"
#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method.h"
#include "scenario/scenario.h"
#include "scenario/scenario_file.h"
#include "support/cli_run.h"
#include "support/error_of.h"
#include "support/test_folder.h"

namespace trajlab {
namespace {

// The lines of `text` after its first `skip` lines.
std::vector<std::string> linesAfter(const std::string& text, size_t skip) {
  std::vector<std::string> lines;
  size_t at = 0;
  while (at < text.size()) {
    const size_t end = text.find('\n', at);
    lines.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  return {lines.begin() + static_cast<long>(std::min(skip, lines.size())), lines.end()};
}

TEST(TrajectoryExports, TheMetadataReadsBackAsWritten) {
  const Scenario paper = loadScenario(kPaper);
  const ExportMeta meta = exportMeta(paper, kPaper, {Method::Cubic, Method::Lspb}, "trajectory");
  EXPECT_EQ(meta.value("trajlab"), trajlabVersion());
  EXPECT_EQ(meta.value("scenario"), paper.name);
  EXPECT_EQ(meta.value("source"), kPaper);
  EXPECT_EQ(meta.value("methods"), "cubic,lspb");
  EXPECT_EQ(meta.value("scenario_fnv1a64").size(), 16u);
  EXPECT_EQ(meta.value("servo_period"), "0.001");
  EXPECT_EQ(nlohmann::json::parse(meta.value("knots"))["segments"], paper.knots.segments);
  // Written and read back: equal, in CSV and in JSON.
  EXPECT_EQ(readCsvMeta(metaCsvLines(meta) + "method,t\ncubic,0\n"), meta);
  EXPECT_EQ(readJsonMeta(nlohmann::ordered_json{{"meta", metaJson(meta)}}.dump()), meta);
  // A scenario changed is another hash; a file without a header has no fields.
  Scenario other = paper;
  other.knots.s = 3;
  EXPECT_NE(exportMeta(other, kPaper, {Method::Cubic}, "trajectory").value("scenario_fnv1a64"),
            meta.value("scenario_fnv1a64"));
  EXPECT_TRUE(readCsvMeta("t,q1\n0,1\n").fields.empty());
  EXPECT_EQ(errorOf([] { readJsonMeta("{\"meta\": [1]}"); }),
            "meta: expected an object of strings");
  // A name with a line break stays on its line.
  other.name = "two\nlines";
  const ExportMeta named = exportMeta(other, kPaper, {Method::Cubic}, "trajectory");
  EXPECT_EQ(readCsvMeta(metaCsvLines(named)), named);
  EXPECT_EQ(named.value("scenario").find('\n'), std::string::npos);
}

TEST(TrajectoryExports, TheLongCsvIsEachMethodsCsvRowForRowWithTheMethodInFront) {
  TestFolder folder;
  const std::string all = folder.file("all.csv");
  const CliResult r = runCli({"plan", kPaper, "--methods", "cubic,lspb", "--out", all});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string text = readFile(all);
  const ExportMeta meta = readCsvMeta(text);
  EXPECT_EQ(meta.value("methods"), "cubic,lspb");
  EXPECT_EQ(meta.value("content"), "trajectory");
  const std::vector<std::string> rows = linesAfter(text, meta.fields.size());
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0] + "\n", kTrajectoriesCsvHeader);
  size_t at = 1;
  for (const std::string id : {"cubic", "lspb"}) {
    const std::string one = folder.file(id + ".csv");
    ASSERT_EQ(runCli({"plan", kPaper, "--method", id, "--out", one}).code, 0);
    const std::vector<std::string> own = linesAfter(readFile(one), 1);  // after its header
    ASSERT_GE(rows.size(), at + own.size());
    for (const std::string& row : own) EXPECT_EQ(rows[at++], id + "," + row);
  }
  EXPECT_EQ(at, rows.size());
}

TEST(TrajectoryExports, TheJsonHoldsTheMetaAndEachMethodsOwnJson) {
  TestFolder folder;
  const std::string all = folder.file("all.json");
  ASSERT_EQ(runCli({"plan", kPaper, "--methods", "linear,cubic", "--out", all}).code, 0);
  const std::string text = readFile(all);
  EXPECT_EQ(readJsonMeta(text).value("methods"), "linear,cubic");
  const nlohmann::ordered_json root = nlohmann::ordered_json::parse(text);
  ASSERT_EQ(root["methods"].size(), 2u);
  const std::string one = folder.file("cubic.json");
  ASSERT_EQ(runCli({"plan", kPaper, "--method", "cubic", "--out", one}).code, 0);
  EXPECT_EQ(root["methods"][1], nlohmann::ordered_json::parse(readFile(one)));
}

TEST(TrajectoryExports, PlanMethodsIsRefusedWithMethodOrStream) {
  const CliResult r =
      runCli({"plan", kPaper, "--methods", "cubic", "--method", "lspb", "--out", "x.csv"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            "trajlab-cli plan: --methods writes several methods to one file: not with --method or "
            "--stream");
}

}  // namespace
}  // namespace trajlab
