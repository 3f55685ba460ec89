// The comparison as Markdown: core's comparisonMarkdown is what `trajlab-cli compare --markdown`
// prints, for every joint choice, with and without the paper's rows; the plain table counts the
// paper's cells as the README states.

#include <gtest/gtest.h>

#include <sstream>

#include "io/comparison_markdown.h"
#include "pipeline/prepared_scenario.h"
#include "scenario/scenario_file.h"
#include "support/cli_run.h"
#include "support/error_of.h"

namespace trajlab {
namespace {

std::vector<MethodOutcome> paperOutcomes() {
  return compareMethods(prepare(loadScenario(kPaper)), everyMethod());
}

TEST(ComparisonMarkdown, IsWhatTheCliPrints) {
  const std::vector<MethodOutcome> outcomes = paperOutcomes();
  struct Case {
    std::vector<std::string> args;
    ComparisonTableOptions options;
  };
  for (const Case& c :
       {Case{{}, {2, false}}, Case{{"--paper"}, {2, true}}, Case{{"--joint", "1"}, {1, false}},
        Case{{"--joint", "worse"}, {0, false}}, Case{{"--joint", "worse", "--paper"}, {0, true}}}) {
    std::vector<std::string> argv{"compare", kPaper, "--markdown"};
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    const CliResult cli = runCli(argv);
    ASSERT_EQ(cli.code, 0) << cli.err;
    EXPECT_EQ(comparisonMarkdown(outcomes, c.options), cli.out) << argv.back();
  }
}

TEST(ComparisonMarkdown, MethodsThatCannotRunAreListedUnderTheTable) {
  // Two segments: the three-segment blocks and the mixed methods cannot run.
  const std::vector<MethodOutcome> outcomes =
      compareMethods(prepare(loadScenario(kPaper, {"knots.segments=2"})), everyMethod());
  const std::string md = comparisonMarkdown(outcomes, {});
  const CliResult cli = runCli({"compare", kPaper, "--markdown", "--set", "knots.segments=2"});
  EXPECT_EQ(md, cli.out);
  EXPECT_NE(md.find("\n\n- 4-3-4… cannot run: "), std::string::npos) << md;
  EXPECT_NE(md.find("| 4-3-4…"), std::string::npos);  // its row says "cannot run (below)"
  EXPECT_NE(md.find("cannot run (below)"), std::string::npos);
}

TEST(ComparisonMarkdown, ThePaperCellsCounted) {
  const ComparisonText text = comparisonText(paperOutcomes(), {2, true});
  EXPECT_EQ(text.paperCells, 98);
  EXPECT_EQ(text.within5, 72);
  EXPECT_EQ(text.within15, 92);
  const ComparisonText without = comparisonText(paperOutcomes(), {2, false});
  EXPECT_EQ(without.paperCells, 0);
}

TEST(ComparisonMarkdown, ABadJointIsRefused) {
  EXPECT_EQ(errorOf([] {
              comparisonText({}, {3, false});
            }),
            "comparison table: joint = 3 must be 0 (the worse), 1 or 2");
}

}  // namespace
}  // namespace trajlab
