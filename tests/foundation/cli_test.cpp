// trajlab-cli: subcommands, exit codes, messages, JSON output.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/cli.h"

namespace trajlab {
namespace {

struct Result {
  int code;
  std::string out, err;
};

Result cli(const std::vector<std::string>& argv) {
  std::ostringstream out, err;
  const int code = cli::run(argv, out, err);
  return {code, out.str(), err.str()};
}

const std::string kPaper = std::string(TRAJLAB_RESOURCE_DIR) + "/scenarios/paper-fig6.json";

TEST(Cli, KnotsOfThePaperExamplePrintsNineKnotsWithShortEndSegments) {
  const Result r = cli({"knots", kPaper});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("9 knots, 8 segments"), std::string::npos) << r.out;
  // The interior/length column: 2.9700 for the first and last segments, 1.0000 inside.
  EXPECT_NE(r.out.find("1 (P0→P1)"), std::string::npos);
  size_t count297 = 0;
  for (size_t at = r.out.find("2.9700"); at != std::string::npos; at = r.out.find("2.9700", at + 1))
    ++count297;
  EXPECT_EQ(count297, 2u) << r.out;
}

TEST(Cli, KnotsJsonIsInSiUnits) {
  const Result r = cli({"knots", kPaper, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["knots"].size(), 9u);
  ASSERT_EQ(j["segments"].size(), 8u);
  EXPECT_EQ(j["knots"][0]["t"].get<double>(), 0.0);
  EXPECT_EQ(j["knots"][0]["x"].get<double>(), 0.496);
  EXPECT_EQ(j["knots"][0]["y"].get<double>(), 0.276);
  EXPECT_EQ(j["knots"][8]["y"].get<double>(), -0.298);
  EXPECT_GT(j["knots"][0]["q"][1].get<double>(), 0.0);
  EXPECT_LT(j["knots"][0]["q"][1].get<double>(), 3.1416);  // radians, not degrees
  const double first = j["segments"][0]["length"], second = j["segments"][1]["length"];
  EXPECT_NEAR(second / first, 2.97, 1e-12);
  EXPECT_NEAR(j["segments"][0]["duration"].get<double>(), first / 0.181, 1e-15);
}

TEST(Cli, SetOverridesTheScenario) {
  const Result r = cli({"knots", kPaper, "--json", "--set", "knots.segments=4", "--set=knots.s=1"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["segments"].size(), 4u);
  EXPECT_NEAR(j["segments"][0]["length"].get<double>(), 0.574 / 4, 1e-15);
}

TEST(Cli, ValidateSaysOkOrListsEveryProblem) {
  const Result ok = cli({"validate", kPaper});
  EXPECT_EQ(ok.code, 0);
  EXPECT_EQ(ok.out, kPaper + ": ok (Paper Fig. 6: straight line x = 0.496 m)\n");
  const Result bad = cli({"validate", kPaper, "--set", "knots.s=0", "--set", "robot.elbow=\"up\""});
  EXPECT_EQ(bad.code, 1);
  EXPECT_EQ(bad.err, kPaper + ": robot.elbow = \"up\": must be an integer\n" + "1 problem found\n");
}

TEST(Cli, ExitCodesForUsageAndBadInput) {
  EXPECT_EQ(cli({}).code, 2);
  EXPECT_EQ(cli({"frobnicate"}).code, 2);
  const Result noFile = cli({"knots"});
  EXPECT_EQ(noFile.code, 2);
  EXPECT_EQ(noFile.err.rfind("trajlab-cli knots: missing SCENARIO file\n", 0), 0u) << noFile.err;
  EXPECT_EQ(cli({"knots", kPaper, "--bogus"}).code, 2);
  const Result missing = cli({"knots", "/nonexistent.json"});
  EXPECT_EQ(missing.code, 1);
  EXPECT_EQ(missing.err, "cannot read /nonexistent.json: No such file or directory\n");
}

TEST(Cli, EverySubcommandHasHelp) {
  const Result overview = cli({"--help"});
  EXPECT_EQ(overview.code, 0);
  for (const std::string name : {"knots", "validate"}) {
    const Result r = cli({name, "--help"});
    EXPECT_EQ(r.code, 0) << name;
    EXPECT_EQ(r.out.rfind("usage: trajlab-cli " + name, 0), 0u) << r.out;
    EXPECT_NE(overview.out.find("  " + name), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace trajlab
