// trajlab-cli sweep, optimize and compare --markdown: outputs, exit codes and exact messages.

#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "plan/method_info.h"
#include "support/cli_run.h"

namespace trajlab {
namespace {

using json = nlohmann::ordered_json;

// The first line of a text.
std::string firstLine(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

// sweep on the paper example with `more` options after SCENARIO.
CliResult sweepCli(std::vector<std::string> more) {
  more.insert(more.begin(), {"sweep", kPaper});
  return runCli(more);
}

TEST(SweepCli, JsonHasTheParamTheValuesAndARowPerMethodAndValue) {
  const CliResult r = sweepCli({"--param", "knots.segments", "--from", "2", "--to", "4", "--steps",
                                "3", "--methods", "block-434,lspb", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["param"], "knots.segments");
  EXPECT_EQ(j["values"].dump(), "[2,3,4]");
  ASSERT_EQ(j["methods"].size(), 2u);
  EXPECT_EQ(j["methods"][0]["id"], "block-434");
  EXPECT_EQ(j["methods"][0]["name"], "4-3-4…");
  EXPECT_EQ(j["methods"][0]["rows"][0].dump(),
            "{\"error\":\"method 'block-434' needs at least 3 knot segments, got 2\"}");
  // A row is compare's: the same keys, in the same order, without id and name.
  const json compare = json::parse(
      runCli({"compare", kPaper, "--json", "--methods", "lspb", "--set", "knots.segments=4"}).out);
  json row = compare["methods"][0];
  row.erase("id");
  row.erase("name");
  EXPECT_EQ(j["methods"][1]["rows"][2].dump(), row.dump());
}

TEST(SweepCli, CsvHasALinePerValueAndAColumnPerMethod) {
  const CliResult r = sweepCli({"--param", "knots.s", "--from", "0.5", "--to", "1", "--steps", "2",
                                "--methods", "lspb,linear", "--csv"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json row = json::parse(
      runCli({"compare", kPaper, "--json", "--methods", "lspb,linear", "--set", "knots.s=1"}).out);
  EXPECT_EQ(r.out, "knots.s,lspb,linear\n0.5,,\n1," +
                       row["methods"][0]["max_path_error_cm"].dump() + "," +
                       row["methods"][1]["max_path_error_cm"].dump() + "\n");
}

TEST(SweepCli, TheTableShowsTheMetricAndWhyAMethodCannotRun) {
  const CliResult r =
      sweepCli({"--param", "knots.segments", "--from", "2", "--to", "3", "--steps", "2",
                "--methods", "block-434,linear", "--metric", "joints.1.max_acc_deg_s2"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(firstLine(r.out),
            "Paper Fig. 6: straight line x = 0.496 m: joints.1.max_acc_deg_s2 at 2 values of "
            "knots.segments");
  EXPECT_NE(r.out.find("\nknots.segments  block-434  linear\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n2                       –"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n– knots.segments = 2, block-434: method 'block-434' needs at least 3 "
                       "knot segments, got 2\n"),
            std::string::npos)
      << r.out;
}

TEST(SweepCli, BFromBelowASweepsDownwards) {
  const CliResult r = sweepCli({"--param", "knots.s", "--from", "3", "--to", "1", "--steps", "3",
                                "--methods", "linear", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["values"].dump(), "[3.0,2.0,1.0]");
}

TEST(SweepCli, UsageErrorsExitTwoWithTheMessage) {
  // --param knots.s --from 1 --to 2 and `more`, where `more` gives --from or --to instead (an
  // option given twice is a usage error of its own).
  const auto usage = [&](std::vector<std::string> more) {
    std::vector<std::string> args = {"--param", "knots.s"};
    for (const char* option : {"--from", "--to"})
      if (std::find(more.begin(), more.end(), option) == more.end())
        args.insert(args.end(), {option, option == std::string("--from") ? "1" : "2"});
    args.insert(args.end(), more.begin(), more.end());
    const CliResult r = sweepCli(args);
    EXPECT_EQ(r.code, 2) << r.out;
    return firstLine(r.err);
  };
  EXPECT_EQ(usage({"--steps", "1"}), "trajlab-cli sweep: --steps 1 is out of range: 2 to 1001");
  EXPECT_EQ(usage({"--steps", "100000"}),
            "trajlab-cli sweep: --steps 100000 is out of range: 2 to 1001");
  EXPECT_EQ(usage({}), "trajlab-cli sweep: missing --steps N");
  EXPECT_EQ(usage({"--steps", "3", "--json", "--csv"}),
            "trajlab-cli sweep: --json and --csv exclude each other");
  EXPECT_EQ(usage({"--steps", "3", "--from", "nan"}),
            "trajlab-cli sweep: --from nan: must be a finite number");
  EXPECT_EQ(usage({"--steps", "3", "--to", "1e400"}),
            "trajlab-cli sweep: --to 1e400: the number is beyond the range of a double (±1.8e308)");
  EXPECT_EQ(usage({"--steps", "3", "--to", "-inf"}),
            "trajlab-cli sweep: --to -inf: must be a finite number");
  EXPECT_EQ(usage({"--steps", "3", "--to", "2x"}), "trajlab-cli sweep: --to 2x: expected a number");
  EXPECT_EQ(firstLine(runCli({"sweep", kPaper, "--from", "1"}).err),
            "trajlab-cli sweep: missing --param KEY");
  EXPECT_EQ(firstLine(runCli({"sweep", kPaper, "--param", "knots.s", "--steps", "2"}).err),
            "trajlab-cli sweep: missing --from");
}

TEST(SweepCli, BadInputExitsOneWithTheMessage) {
  const auto bad = [](std::vector<std::string> more) {
    const CliResult r = sweepCli(more);
    EXPECT_EQ(r.code, 1) << r.out;
    return r.err;
  };
  // An unknown key: the --set error as it is.
  EXPECT_EQ(bad({"--param", "knots.foo", "--from", "1", "--to", "2", "--steps", "2"}),
            kPaper + ": knots.foo: unknown key (known: error, mode, s, segments, tolerance_cm)\n");
  EXPECT_EQ(bad({"--param", "knots.s", "--from", "1", "--to", "2", "--steps", "2", "--metric",
                 "max_err"}),
            "unknown metric 'max_err' (known: max_path_error_cm, mean_path_error_cm, "
            "geometric.max_path_error_cm, …)\n");
  EXPECT_EQ(
      bad({"--param", "knots.s", "--from", "1", "--to", "2", "--steps", "2", "--methods", "nope"})
          .substr(0, 30),
      "unknown planner method 'nope' ");
}

TEST(OptimizeCli, JsonHasTheAnswerAndEveryLimit) {
  const CliResult r = runCli({"optimize", kPaper, "--param", "knots.s", "--from", "1", "--to", "6",
                              "--method", "cubic", "--limit", "joints.1.max_acc_deg_s2<=700",
                              "--limit=max_path_error_cm<=0.7", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"param", "best_value", "objective", "constraints",
                                            "evaluations"}));
  EXPECT_EQ(j["param"], "knots.s");
  ASSERT_EQ(j["constraints"].size(), 2u);
  EXPECT_EQ(j["constraints"][0]["metric"], "joints.1.max_acc_deg_s2");
  EXPECT_EQ(j["constraints"][0]["limit"].get<double>(), 700);
  EXPECT_LE(j["constraints"][0]["value"].get<double>(), 700);
  EXPECT_EQ(j["constraints"][1]["metric"], "max_path_error_cm");
  EXPECT_EQ(j["constraints"][1]["value"], j["objective"]);
  EXPECT_GT(j["best_value"].get<double>(), 3);
  EXPECT_LT(j["best_value"].get<double>(), 3.2);
}

TEST(OptimizeCli, TextNamesTheValueTheMethodAndTheSearch) {
  const CliResult r = runCli({"optimize", kPaper, "--param", "knots.segments", "--from", "3",
                              "--to", "6", "--method", "lspb", "--minimize", "mean_path_error_cm"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(firstLine(r.out),
            "knots.segments = 6 minimises mean_path_error_cm for LSPB (lspb) with knots.segments "
            "from 3 to 6:");
  EXPECT_NE(r.out.find("\n4 values planned: every integer from 3 to 6\n"), std::string::npos)
      << r.out;
}

TEST(OptimizeCli, ErrorsExitWithTheMessage) {
  const auto run = [](std::vector<std::string> more) {
    more.insert(more.begin(), {"optimize", kPaper, "--param", "knots.s"});
    return runCli(more);
  };
  const CliResult reversed = run({"--from", "5", "--to", "1"});
  EXPECT_EQ(reversed.code, 2);
  EXPECT_EQ(firstLine(reversed.err), "trajlab-cli optimize: --from 5 must be below --to 1");
  const CliResult limit = run({"--from", "1", "--to", "5", "--limit", "max_path_error_cm<0.1"});
  EXPECT_EQ(limit.code, 2);
  EXPECT_EQ(firstLine(limit.err),
            "trajlab-cli optimize: --limit max_path_error_cm<0.1: expected METRIC<=VALUE");
  const CliResult value = run({"--from", "1", "--to", "5", "--limit", "max_path_error_cm<=nan"});
  EXPECT_EQ(value.code, 2);
  EXPECT_EQ(firstLine(value.err),
            "trajlab-cli optimize: --limit max_path_error_cm<=nan: must be a finite number");
  const CliResult impossible = run(
      {"--from", "1", "--to", "6", "--method", "cubic", "--limit", "joints.1.max_acc_deg_s2<=10"});
  EXPECT_EQ(impossible.code, 1);
  EXPECT_EQ(
      impossible.err,
      "no value of knots.s from 1 to 6 meets joints.1.max_acc_deg_s2 <= 10 for method 'cubic' (21 "
      "values tried); the least violating is knots.s = 1: joints.1.max_acc_deg_s2 = "
      "273.959\n");
  const CliResult metric =
      run({"--from", "1", "--to", "6", "--minimize", "joints.2.max_vel_deg_s"});
  EXPECT_EQ(metric.code, 1);
  EXPECT_EQ(metric.err,
            "unknown metric 'joints.2.max_vel_deg_s' (known: joints.0.max_vel_deg_s, "
            "joints.1.max_vel_deg_s)\n");
}

TEST(CompareCli, MarkdownIsTheTableWithThePaperSRowsUnderOurs) {
  const CliResult r = runCli({"compare", kPaper, "--markdown", "--paper"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(firstLine(r.out),
            "| method                | max err [deg] | max err [cm] | mean err [deg] | mean err "
            "[cm] | max vel [deg/s] | mean vel [deg/s] | max acc [deg/s²] | mean acc [deg/s²] |");
  EXPECT_NE(r.out.find("\n|:----------------------|--------------:|-------------:|"),
            std::string::npos);
  EXPECT_NE(r.out.find("\n| Linear + 3-2(3)…3     |         0.181 |        0.067 |          0.046 "
                       "|         0.017 |           32.20 |            14.99 |             δ(t) "
                       "|             38.37 |\n| paper (ours vs paper) |     0.178 +2% |    0.063 "
                       "+6% |      0.044 +4% |     0.016 +5% |       32.38 -1% |        14.91 +1% "
                       "|             δ(t) |         38.59 -1% |\n"),
            std::string::npos)
      << r.out;
  // Every method with the paper's rows for those of Table 2, the header and the alignment row.
  const auto paperRows =
      std::count_if(allMethods().begin(), allMethods().end(),
                    [](const MethodInfo& m) { return m.paperTable2.has_value(); });
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 2 + std::ssize(allMethods()) + paperRows);
  EXPECT_EQ(runCli({"compare", kPaper, "--markdown", "--json"}).code, 2);
}

}  // namespace
}  // namespace trajlab
