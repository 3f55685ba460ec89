// The comparison's exports, byte for byte as they were before the metric columns became one
// schema (core/metrics/metric_columns.h): `trajlab-cli compare` as text, --paper, --joint worse,
// --json and --markdown, on the paper's example and with two segments (where the three-segment
// blocks and the mixed methods cannot run), the CSV file, a row measured on-line (the lists not
// kept) and the metrics a sweep can name. A mismatch leaves the new text beside the test binary
// (NAME.actual) to compare with tests/output/golden/NAME.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "common/file_io.h"
#include "io/comparison_file.h"
#include "pipeline/prepared_scenario.h"
#include "scenario/scenario_file.h"
#include "support/cli_run.h"
#include "tune/metric_path.h"

namespace trajlab {
namespace {

// Checks `text` against the golden file `name`; on a mismatch writes it as NAME.actual.
void expectGolden(const std::string& name, const std::string& text) {
  const std::string golden = readFile(std::string(TRAJLAB_GOLDEN_DIR) + "/" + name);
  if (text == golden) return;
  const std::string actual = std::string(TRAJLAB_ACTUAL_DIR) + "/" + name + ".actual";
  std::ofstream(actual, std::ios::binary) << text;
  ADD_FAILURE() << name << " differs from its golden file; the new text is in " << actual;
}

// What `trajlab-cli compare SCENARIO ARGS…` prints on the paper example.
std::string compareOutput(const std::vector<std::string>& args) {
  std::vector<std::string> argv{"compare", kPaper};
  argv.insert(argv.end(), args.begin(), args.end());
  const CliResult cli = runCli(argv);
  EXPECT_EQ(cli.code, 0) << cli.err;
  return cli.out;
}

const std::vector<std::string> kTwoSegments{"--set", "knots.segments=2"};

std::vector<std::string> twoSegments(std::vector<std::string> args) {
  args.insert(args.end(), kTwoSegments.begin(), kTwoSegments.end());
  return args;
}

TEST(ComparisonExports, TheTextTablesAreAsBefore) {
  expectGolden("compare_paper.txt", compareOutput({}));
  expectGolden("compare_paper_paper.txt", compareOutput({"--paper"}));
  expectGolden("compare_paper_worse.txt", compareOutput({"--joint", "worse"}));
  expectGolden("compare_paper_joint1.txt", compareOutput({"--joint", "1", "--paper"}));
  expectGolden("compare_two_segments.txt", compareOutput(twoSegments({"--paper"})));
}

TEST(ComparisonExports, TheMarkdownIsAsBefore) {
  expectGolden("compare_paper_paper.md", compareOutput({"--markdown", "--paper"}));
  expectGolden("compare_paper_worse.md", compareOutput({"--markdown", "--joint", "worse"}));
  expectGolden("compare_two_segments.md", compareOutput(twoSegments({"--markdown"})));
}

TEST(ComparisonExports, TheJsonIsAsBefore) {
  expectGolden("compare_paper.json", compareOutput({"--json"}));
  expectGolden("compare_two_segments.json", compareOutput(twoSegments({"--json"})));
  // Beyond the listed segments a row keeps the counts alone: its lists are null.
  expectGolden("compare_unlisted.json", compareOutput({"--json", "--methods", "linear,lspb+cubic",
                                                       "--set", "knots.segments=1001"}));
}

TEST(ComparisonExports, TheCsvIsAsBefore) {
  expectGolden("comparison_paper.csv",
               comparisonCsv(compareMethods(prepare(loadScenario(kPaper)), everyMethod())));
  expectGolden("comparison_two_segments.csv",
               comparisonCsv(compareMethods(prepare(loadScenario(kPaper, {"knots.segments=2"})),
                                            everyMethod())));
}

TEST(ComparisonExports, TheMetricsASweepNamesAreAsBefore) {
  std::string text;
  for (const std::string& metric : knownMetrics()) text += metric + "\n";
  expectGolden("known_metrics.txt", text);
}

}  // namespace
}  // namespace trajlab
