// trajlab-cli simulate: a tracked row for every method, the JSON keys of compare's rows, the CSV
// columns, and errors that name the file and the key.

#include <gtest/gtest.h>

#include "io/export_meta.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "common/file_io.h"
#include "support/cli_run.h"

namespace trajlab {
namespace {

namespace fs = std::filesystem;

TEST(SimCli, AllJsonHasATrackedRowWithCompareKeysForEveryMethod) {
  const CliResult r = runCli({"simulate", kPaper, "--all", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::ordered_json::parse(r.out);
  // Simulated time over wall time: a figure of the machine, only asked to be a positive number.
  EXPECT_GT(j["real_time_factor"].get<double>(), 0.0);
  EXPECT_EQ(j["timestep_s"].get<double>(), 0.0005);
  EXPECT_GT(j["steps"].get<long long>(), 15 * 6000);
  const auto compare = nlohmann::ordered_json::parse(runCli({"compare", kPaper, "--json"}).out);
  ASSERT_EQ(j["methods"].size(), compare["methods"].size());
  for (size_t i = 0; i < j["methods"].size(); ++i) {
    const auto& m = j["methods"][i];
    const auto& row = compare["methods"][i];
    EXPECT_EQ(m["id"], row["id"]);
    for (const char* part : {"planned", "tracked"}) {
      std::vector<std::string> keys, rowKeys;
      for (const auto& [k, v] : m[part].items()) keys.push_back(k);
      for (const auto& [k, v] : row.items())
        if (k != "id" && k != "name") rowKeys.push_back(k);
      EXPECT_EQ(keys, rowKeys) << m["id"] << " " << part;
    }
    EXPECT_EQ(m["planned"], [&] {
      auto copy = row;
      copy.erase("id");
      copy.erase("name");
      return copy;
    }());
    EXPECT_EQ(m["tracking"]["max_error_deg"].size(), 2u);
    EXPECT_FALSE(m["tracking"]["saturated"].get<bool>());
  }
}

TEST(SimCli, CsvHasThePlanColumnsAndTheActualOnes) {
  const fs::path file = fs::temp_directory_path() / "trajlab-simulate-test.csv";
  const CliResult r = runCli({"simulate", kPaper, "--method", "lspb", "--out", file.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string text = readFile(file.string());
  fs::remove(file);
  // What made it first (a changed format: the "# key: value" lines are new), then the columns.
  const ExportMeta meta = readCsvMeta(text);
  EXPECT_EQ(meta.value("content"), "simulation");
  EXPECT_EQ(meta.value("methods"), "lspb");
  EXPECT_EQ(meta.value("source"), kPaper);
  const size_t columns = text.find("\nt,") + 1;
  EXPECT_EQ(text.substr(0, columns), metaCsvLines(meta));
  EXPECT_EQ(text.substr(columns, text.find('\n', columns) - columns),
            "t,q1,q2,dq1,dq2,ddq1,ddq2,x,y,q1_act,q2_act,dq1_act,dq2_act,tau1,tau2,x_act,y_act");
  EXPECT_NE(r.out.find("LSPB"), std::string::npos) << r.out;
}

TEST(SimCli, BadServoKeyNamesTheFileAndTheKey) {
  const CliResult r = runCli({"simulate", kPaper, "--set", "servo.timestep=0"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, kPaper + ": servo.timestep = 0 must be positive [s]\n");
}

TEST(SimCli, UsageErrors) {
  EXPECT_EQ(runCli({"simulate", kPaper, "--all", "--method", "lspb"}).code, 2);
  EXPECT_EQ(runCli({"simulate", kPaper, "--all", "--out", "x.csv"}).code, 2);
}

}  // namespace
}  // namespace trajlab
