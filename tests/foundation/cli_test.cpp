// trajlab-cli: subcommands, exit codes, messages, JSON output.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/file_io.h"

#include "support/cli_run.h"
#include "plan/method_info.h"

namespace trajlab {
namespace {

TEST(Cli, KnotsOfThePaperExamplePrintsNineKnotsWithShortEndSegments) {
  const CliResult r = runCli({"knots", kPaper});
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
  const CliResult r = runCli({"knots", kPaper, "--json"});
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
  const CliResult r =
      runCli({"knots", kPaper, "--json", "--set", "knots.segments=4", "--set=knots.s=1"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["segments"].size(), 4u);
  EXPECT_NEAR(j["segments"][0]["length"].get<double>(), 0.574 / 4, 1e-15);
}

TEST(Cli, ValidateSaysOkOrListsEveryProblem) {
  const CliResult ok = runCli({"validate", kPaper});
  EXPECT_EQ(ok.code, 0);
  EXPECT_EQ(ok.out, kPaper + ": ok (Paper Fig. 6: straight line x = 0.496 m)\n");
  const CliResult bad =
      runCli({"validate", kPaper, "--set", "knots.s=0", "--set", "robot.elbow=\"up\""});
  EXPECT_EQ(bad.code, 1);
  EXPECT_EQ(bad.err, kPaper + ": robot.elbow = \"up\": must be an integer\n" + kPaper +
                         ": knots.s = 0 must be at least 1\n2 problems found\n");
}

TEST(Cli, ExitCodesForUsageAndBadInput) {
  EXPECT_EQ(runCli({}).code, 2);
  EXPECT_EQ(runCli({"frobnicate"}).code, 2);
  const CliResult noFile = runCli({"knots"});
  EXPECT_EQ(noFile.code, 2);
  EXPECT_EQ(noFile.err.rfind("trajlab-cli knots: missing SCENARIO file\n", 0), 0u) << noFile.err;
  EXPECT_EQ(runCli({"knots", kPaper, "--bogus"}).code, 2);
  const CliResult folder = runCli({"knots", "/tmp"});
  EXPECT_EQ(folder.code, 1);
  EXPECT_EQ(folder.err, "cannot read /tmp: it is a folder\n");
  EXPECT_EQ(runCli({"compare", kPaper, "--methods", ""}).code, 2);
  const CliResult trailing = runCli({"compare", kPaper, "--methods", "lspb,"});
  EXPECT_EQ(trailing.code, 2);
  EXPECT_EQ(trailing.err.rfind("trajlab-cli compare: --methods 'lspb,': empty method id", 0), 0u)
      << trailing.err;
  const CliResult missing = runCli({"knots", "/nonexistent.json"});
  EXPECT_EQ(missing.code, 1);
  EXPECT_EQ(missing.err, "cannot read /nonexistent.json: No such file or directory\n");
}

// An option given twice used to be taken, the last one winning (`plan --out a --out b` wrote b,
// `sweep --param x --param y` swept y): which one was meant is not for TrajLab to guess, so it is
// a usage error, as the README says. --set and the repeatable --limit may come more than once.
TEST(Cli, AnOptionGivenTwiceIsAUsageError) {
  // The first line of a usage error (exit 2, the usage after it).
  const auto usage = [](const std::vector<std::string>& argv) {
    const CliResult r = runCli(argv);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("\n\nusage: trajlab-cli " + argv[0]), std::string::npos) << r.err;
    return r.err.substr(0, r.err.find('\n'));
  };
  EXPECT_EQ(usage({"plan", kPaper, "--out", "/tmp/a.csv", "--out=/tmp/b.csv"}),
            "trajlab-cli plan: --out is given twice (/tmp/a.csv, then /tmp/b.csv): give it once");
  EXPECT_EQ(usage({"sweep", kPaper, "--param", "knots.s", "--param", "knots.segments", "--from",
                   "1", "--to", "2", "--steps", "2"}),
            "trajlab-cli sweep: --param is given twice (knots.s, then knots.segments): give it "
            "once");
  EXPECT_EQ(usage({"knots", kPaper, "--json", "--json"}),
            "trajlab-cli knots: --json is given twice: give it once");
  // What may repeat still does.
  EXPECT_EQ(runCli({"knots", kPaper, "--set", "knots.s=1", "--set", "knots.s=2"}).code, 0);
  const CliResult limits = runCli({"optimize", kPaper, "--param", "knots.s", "--from", "1", "--to",
                                   "3", "--limit", "x<=1", "--limit", "x<=1"});
  EXPECT_EQ(limits.err.find("given twice"), std::string::npos) << limits.err;
}

std::string tempFile(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "trajlab-cli-test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

TEST(Cli, PlanWritesTheSampledTrajectoryAsCsvWithFullPrecision) {
  const std::string out = tempFile("plan.csv");
  const CliResult r = runCli({"plan", kPaper, "--method", "lspb", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string text = readFile(out);
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "t,q1,q2,dq1,dq2,ddq1,ddq2,x,y");
  int rows = 0;
  std::string first, last;
  while (std::getline(lines, line)) {
    if (rows == 0) first = line;
    last = line;
    ++rows;
  }
  // 0.574 m at 0.181 m/s = 3.1713… s: samples at 0, 1, …, 3171 ms, then the end time.
  EXPECT_EQ(rows, 3173);
  EXPECT_EQ(first.rfind("0,", 0), 0u) << first;
  // The last row is the end knot: x = 0.496, y = −0.298 to the last digits, at rest.
  std::vector<double> v;
  std::stringstream cells(last);
  for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
  ASSERT_EQ(v.size(), 9u);
  EXPECT_NEAR(v[0], 0.574 / 0.181, 1e-15);
  EXPECT_NEAR(v[7], 0.496, 1e-15);
  EXPECT_NEAR(v[8], -0.298, 1e-15);
  EXPECT_EQ(v[3], 0.0);
  EXPECT_EQ(v[4], 0.0);
  std::filesystem::remove(out);
}

TEST(Cli, PlanJsonHoldsKnotsPiecesAndSamples) {
  const std::string out = tempFile("plan.json");
  const CliResult r = runCli({"plan", kPaper, "--out", out, "--set", "planner.method=\"cubic\""});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(readFile(out));
  EXPECT_EQ(j["method"], "cubic");
  EXPECT_EQ(j["knots"].size(), 9u);
  ASSERT_EQ(j["pieces"].size(), 8u);  // one cubic per segment
  EXPECT_EQ(j["pieces"][0]["degree"], 3);
  EXPECT_EQ(j["pieces"][0]["coefficients"][0].size(), 4u);
  EXPECT_EQ(j["pieces"][1]["block"], 0);  // segments 1 and 2 form block 0
  EXPECT_EQ(j["pieces"][2]["block"], 1);
  EXPECT_EQ(j["samples"]["t"].size(), 3173u);
  // The first coefficient of each piece is the knot's joint value.
  EXPECT_EQ(j["pieces"][3]["coefficients"][1][0].get<double>(),
            j["knots"][3]["q"][1].get<double>());
  std::filesystem::remove(out);
}

TEST(Cli, PlanRefusesAnUnknownFormatAndWritesNothing) {
  const std::string out = tempFile("plan.txt");
  std::filesystem::remove(out);
  const CliResult r = runCli({"plan", kPaper, "--out", out});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, out + ": unknown trajectory format '.txt' (use .csv or .json)\n");
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(runCli({"plan", kPaper}).code, 2);  // no --out
  const CliResult unknown =
      runCli({"plan", kPaper, "--method", "nope", "--out", tempFile("x.csv")});
  EXPECT_EQ(unknown.code, 1);
  EXPECT_EQ(unknown.err.rfind("unknown planner method 'nope' (known: linear, ", 0), 0u)
      << unknown.err;
}

TEST(Cli, CompareJsonHasEveryMethodBothErrorDefinitionsAndEveryJoint) {
  const CliResult r = runCli({"compare", kPaper, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["methods"].size(), allMethods().size());
  for (const auto& m : j["methods"]) {
    for (const char* key : {"id", "name", "duration_s", "max_path_error_cm", "mean_path_error_cm",
                            "geometric", "joints", "continuity"})
      EXPECT_TRUE(m.contains(key)) << m["id"] << " " << key;
    ASSERT_EQ(m["joints"].size(), 2u);
    ASSERT_EQ(m["geometric"]["joints"].size(), 2u);
    EXPECT_EQ(m["continuity"].size(), 9u);
    for (const char* key : {"max_path_error_deg", "mean_path_error_deg", "max_vel_deg_s",
                            "mean_vel_deg_s", "max_acc_deg_s2", "mean_acc_deg_s2",
                            "mean_acc_incl_impulses_deg_s2", "impulses", "max_jerk_deg_s3"})
      EXPECT_TRUE(m["joints"][1].contains(key)) << key;
  }
  // Linear interpolation: impulses at all 9 knots, an impulsive mean acceleration.
  const auto& linear = j["methods"][0];
  EXPECT_EQ(linear["id"], "linear");
  EXPECT_EQ(linear["joints"][1]["impulses"].size(), 9u);
  EXPECT_EQ(linear["joints"][1]["max_acc_deg_s2"].get<double>(), 0.0);
  EXPECT_GT(linear["joints"][1]["mean_acc_incl_impulses_deg_s2"].get<double>(), 30.0);
}

TEST(Cli, CompareChosenMethodsJointAndPaperColumns) {
  const CliResult two = runCli({"compare", kPaper, "--json", "--methods", "lspb,cubic"});
  ASSERT_EQ(two.code, 0) << two.err;
  const auto j = nlohmann::json::parse(two.out);
  ASSERT_EQ(j["methods"].size(), 2u);
  EXPECT_EQ(j["methods"][0]["id"], "lspb");
  const CliResult paper = runCli({"compare", kPaper, "--paper"});
  ASSERT_EQ(paper.code, 0);
  EXPECT_NE(paper.out.find("paper (ours vs paper)"), std::string::npos);
  EXPECT_NE(paper.out.find("Agreement with the paper's Table 2: "), std::string::npos);
  EXPECT_EQ(runCli({"compare", kPaper, "--joint", "3"}).code, 2);
}

TEST(Cli, CostJsonCountsEveryMethod) {
  const CliResult r = runCli({"cost", "--json", "--segments", "8", "--h", "10"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["methods"].size(), allMethods().size());
  for (const auto& m : j["methods"]) {
    EXPECT_TRUE(m["linear_in_n"].get<bool>()) << m["id"];
    EXPECT_GT(m["both_joints"]["planning"]["add"].get<int>(), 0) << m["id"];
  }
  EXPECT_EQ(j["methods"][1]["paper_formula"]["text"], "[(6+3h)a + (10+6h)m + 1d]n");
}

TEST(Cli, EverySubcommandHasHelp) {
  const CliResult overview = runCli({"--help"});
  EXPECT_EQ(overview.code, 0);
  for (const std::string name : {"knots", "validate", "plan", "compare", "cost"}) {
    const CliResult r = runCli({name, "--help"});
    EXPECT_EQ(r.code, 0) << name;
    EXPECT_EQ(r.out.rfind("usage: trajlab-cli " + name, 0), 0u) << r.out;
    EXPECT_NE(overview.out.find("  " + name), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace trajlab
