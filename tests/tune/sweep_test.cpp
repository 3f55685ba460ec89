// Sweeps: every row exactly the compare --json row at --set KEY=value, the values (linear,
// integer keys rounded), cancellation between values, and the exact errors.

#include <gtest/gtest.h>

#include <cmath>

#include "io/number_text.h"
#include "plan/method.h"
#include "scenario/scenario.h"
#include "scenario/scenario_file.h"
#include "support/cli_run.h"
#include "support/error_of.h"
#include "tune/metric_path.h"
#include "tune/sweep.h"
#include "tune/swept_key.h"

namespace trajlab {
namespace {

using json = nlohmann::ordered_json;

// The rows `compare --json --methods IDS --set KEY=TEXT [--set KEY2=TEXT2]` prints, without id
// and name.
std::vector<json> compareRows(const std::string& ids, const std::string& setting,
                              const std::string& setting2 = "") {
  std::vector<std::string> args{"compare", kPaper, "--json", "--methods", ids, "--set", setting};
  if (!setting2.empty()) args.insert(args.end(), {"--set", setting2});
  const CliResult r = runCli(args);
  EXPECT_EQ(r.code, 0) << r.err;
  std::vector<json> rows;
  const json parsed = json::parse(r.out);
  for (json row : parsed["methods"]) {
    row.erase("id");
    row.erase("name");
    rows.push_back(row);
  }
  return rows;
}

TEST(Sweep, RowsAreExactlyThoseOfCompareAtEachValue) {
  const SweepResult r =
      sweep(loadScenario(kPaper), kPaper, {"knots.s", 1, 4, 3, {Method::Cubic, Method::Lspb}});
  EXPECT_EQ(r.key, "knots.s");
  EXPECT_FALSE(r.integer);
  ASSERT_EQ(r.values, (std::vector<double>{1, 2.5, 4}));
  ASSERT_EQ(r.methods.size(), 2u);
  EXPECT_EQ(r.methods[0].method, Method::Cubic);
  for (size_t v = 0; v < r.values.size(); ++v) {
    const std::vector<json> rows = compareRows("cubic,lspb", "knots.s=" + exactNumber(r.values[v]));
    ASSERT_EQ(rows.size(), 2u);
    for (size_t m = 0; m < 2; ++m) {
      EXPECT_FALSE(r.methods[m].rows[v].contains("error"));
      EXPECT_EQ(r.methods[m].rows[v], rows[m]) << "value " << r.values[v] << ", method " << m;
    }
  }
}

// The sweep plot's mark of the current value: the number the scenario as saved holds at the key.
TEST(Sweep, TheSavedKeyValueIsTheScenariosNumberAndNoneForOtherKeys) {
  const Scenario paper = loadScenario(kPaper);
  EXPECT_EQ(savedKeyValue(paper, "knots.s"), paper.knots.s);
  EXPECT_EQ(savedKeyValue(paper, "knots.segments"), paper.knots.segments);
  EXPECT_EQ(savedKeyValue(paper, "robot.joint_limits_deg.1.0"), paper.robot.jointLimitsDeg[1][0]);
  EXPECT_EQ(savedKeyValue(paper, "knots.no_such_key"), std::nullopt);
  EXPECT_EQ(savedKeyValue(paper, "planner.method"), std::nullopt);  // not a number
}

TEST(Sweep, AnIntegerKeyIsRoundedAndAMethodThatCannotRunGetsCompareSError) {
  const SweepResult r = sweep(loadScenario(kPaper), kPaper,
                              {"knots.segments", 2, 3, 2, {Method::Block434, Method::Linear}});
  EXPECT_TRUE(r.integer);
  ASSERT_EQ(r.values, (std::vector<double>{2, 3}));
  EXPECT_EQ(r.methods[0].rows[0],
            json({{"error", "method 'block-434' needs at least 3 knot segments, got 2"}}));
  for (size_t v = 0; v < 2; ++v) {
    const std::vector<json> rows =
        compareRows("block-434,linear", "knots.segments=" + std::to_string(int(r.values[v])));
    EXPECT_EQ(r.methods[0].rows[v], rows[0]);
    EXPECT_EQ(r.methods[1].rows[v], rows[1]);
  }
  EXPECT_EQ(sweepJson(r)["values"].dump(), "[2,3]");
}

TEST(Sweep, AValueTheScenarioRefusesGivesEveryMethodCompareSMessage) {
  const SweepResult r =
      sweep(loadScenario(kPaper), kPaper, {"knots.s", 0.5, 1, 2, {Method::Cubic, Method::Lspb}});
  const CliResult c = runCli({"compare", kPaper, "--json", "--set", "knots.s=0.5"});
  EXPECT_EQ(c.code, 1);
  EXPECT_EQ(c.err, kPaper + ": knots.s = 0.5 must be at least 1\n");
  for (const SweptMethod& m : r.methods) {
    EXPECT_EQ(m.rows[0], json({{"error", kPaper + ": knots.s = 0.5 must be at least 1"}}));
    EXPECT_FALSE(m.rows[1].contains("error"));
  }
}

TEST(Sweep, ValuesAreLinearFromAToBAndIntegerKeysKeepTheirRepeats) {
  EXPECT_EQ(sweepValues({"k", 1, 2, 5, {Method::Linear}}, false),
            (std::vector<double>{1, 1.25, 1.5, 1.75, 2}));
  // B below A: downwards, the ends exact.
  EXPECT_EQ(sweepValues({"k", 5, 1, 3, {Method::Linear}}, false), (std::vector<double>{5, 3, 1}));
  EXPECT_EQ(sweepValues({"k", 0.1, 0.7, 7, {Method::Linear}}, false).back(), 0.7);
  // 2, 2.5, 3, 3.5, 4 rounded half away from zero.
  EXPECT_EQ(sweepValues({"k", 2, 4, 5, {Method::Linear}}, true),
            (std::vector<double>{2, 3, 3, 4, 4}));
  EXPECT_FALSE(std::signbit(sweepValues({"k", -0.4, 0, 2, {Method::Linear}}, true)[0]));
}

TEST(Sweep, CancelStopsBetweenValuesAndLeavesTheScenarioAsItWas) {
  const Scenario base = loadScenario(kPaper);
  const std::string before = scenarioToJson(base);
  CancelToken token;
  std::vector<std::pair<int, int>> heard;
  EXPECT_THROW(sweep(
                   base, kPaper, {"knots.s", 1, 3, 5, {Method::Cubic}},
                   [&](int done, int total) {
                     heard.push_back({done, total});
                     if (done == 2) token.cancel();
                   },
                   &token),
               Cancelled);
  EXPECT_EQ(heard, (std::vector<std::pair<int, int>>{{1, 5}, {2, 5}}));
  EXPECT_EQ(scenarioToJson(base), before);
}

TEST(Sweep, TheTokenHearsTheFractionDone) {
  std::vector<double> fractions;
  CancelToken token([&](double f) { fractions.push_back(f); });
  sweep(loadScenario(kPaper), kPaper, {"knots.s", 1, 2, 2, {Method::Linear}}, {}, &token);
  EXPECT_EQ(fractions, (std::vector<double>{0.5, 1.0}));
}

TEST(Sweep, BadSpecsAndKeysAreRefusedBeforeAnyValueIsPlanned) {
  const Scenario base = loadScenario(kPaper);
  const auto refusal = [&](SweepSpec spec) { return errorOf([&] { sweep(base, kPaper, spec); }); };
  EXPECT_EQ(refusal({"knots.s", 1, 2, 1, {Method::Linear}}),
            "sweep steps = 1 must be an integer from 2 to 1001");
  EXPECT_EQ(refusal({"knots.s", 1, 2, 100000, {Method::Linear}}),
            "sweep steps = 100000 must be an integer from 2 to 1001");
  EXPECT_EQ(refusal({"knots.s", NAN, 2, 3, {Method::Linear}}),
            "knots.s from nan to 2: the ends must be finite numbers");
  EXPECT_EQ(refusal({"knots.s", 1, INFINITY, 3, {Method::Linear}}),
            "knots.s from 1 to inf: the ends must be finite numbers");
  EXPECT_EQ(refusal({"knots.s", 1, 2, 3, {}}), "a sweep needs at least one method");
  // The key: what --set says of it, or that it holds no number.
  EXPECT_EQ(refusal({"knots.foo", 1, 2, 3, {Method::Linear}}),
            kPaper + ": knots.foo: unknown key (known: error, mode, s, segments, tolerance_cm)");
  EXPECT_EQ(refusal({"knots.s.x", 1, 2, 3, {Method::Linear}}),
            "--set knots.s.x=1: 'knots.s' is not an object");
  EXPECT_EQ(refusal({"planner.method", 1, 2, 3, {Method::Linear}}),
            "planner.method = \"linear+overlapped\": the swept key must be a number");
  EXPECT_EQ(refusal({"knots", 1, 2, 3, {Method::Linear}}),
            "knots = {\"mode\":\"segments\",\"segments\":8,\"s\":2.97}: the swept key must be a "
            "number");
}

TEST(Sweep, AKeyTheSavedScenarioLacksIsTakenWhenSetWorks) {
  // planner.alpha is not saved while unset: probed at A, a real key.
  const SweepResult r =
      sweep(loadScenario(kPaper), kPaper, {"planner.alpha", 20, 40, 2, {Method::LinearOverlapped}});
  EXPECT_FALSE(r.integer);
  EXPECT_EQ(r.methods[0].rows[0], compareRows("linear+overlapped", "planner.alpha=20").front());
  EXPECT_EQ(errorOf([] {
              sweep(loadScenario(kPaper), kPaper, {"planner.alpha", -1, 4, 2, {Method::Linear}});
            }),
            kPaper + ": planner.alpha = -1 must be positive and at most 1e+06 [rad/s^2]");
}

// --- Two keys ---

SweepSpec twoKeys(std::vector<Method> methods) {
  SweepSpec spec{"knots.s", 1, 4, 2, std::move(methods)};
  spec.second = SweepAxis{"knots.segments", 6, 10, 3};
  return spec;
}

TEST(Sweep2d, TheGridIsExactlyCompareAtEachPoint) {
  const SweepResult r =
      sweep(loadScenario(kPaper), kPaper, twoKeys({Method::Cubic, Method::Block434}));
  EXPECT_TRUE(r.twoKeys());
  EXPECT_EQ(r.key2, "knots.segments");
  EXPECT_TRUE(r.integer2);
  ASSERT_EQ(r.values, (std::vector<double>{1, 4}));
  ASSERT_EQ(r.values2, (std::vector<double>{6, 8, 10}));
  ASSERT_EQ(r.methods[0].rows.size(), 6u);
  // Every point, value for value (two of the six would do; all of them are cheap).
  for (size_t i = 0; i < 2; ++i)
    for (size_t j = 0; j < 3; ++j) {
      const std::vector<json> rows =
          compareRows("cubic,block-434", "knots.s=" + exactNumber(r.values[i]),
                      "knots.segments=" + std::to_string(int(r.values2[j])));
      for (size_t m = 0; m < 2; ++m) {
        EXPECT_FALSE(r.row(m, i, j).contains("error"));
        EXPECT_EQ(r.row(m, i, j), rows[m]) << i << ", " << j << ", method " << m;
      }
    }
  // The JSON: the grid [N][M], the values of both keys.
  const json j = sweepJson(r);
  EXPECT_EQ(j["param2"], "knots.segments");
  EXPECT_EQ(j["values"].dump(), "[1.0,4.0]");
  EXPECT_EQ(j["values2"].dump(), "[6,8,10]");
  ASSERT_EQ(j["methods"][1]["rows"].size(), 2u);
  ASSERT_EQ(j["methods"][1]["rows"][0].size(), 3u);
  EXPECT_EQ(j["methods"][1]["rows"][1][2], r.row(1, 1, 2));
}

TEST(Sweep2d, AOneKeySweepKeepsItsJsonShape) {
  const json j =
      sweepJson(sweep(loadScenario(kPaper), kPaper, {"knots.s", 1, 2, 2, {Method::Linear}}));
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"param", "values", "methods"}));
  EXPECT_EQ(j["methods"][0]["rows"].size(), 2u);
  EXPECT_TRUE(j["methods"][0]["rows"][0].is_object());
}

TEST(Sweep2d, ThePointsAreCountedAndAPointTheScenarioRefusesGetsCompareSMessage) {
  SweepSpec spec{"knots.s", 0.5, 1, 2, {Method::Cubic}};
  spec.second = SweepAxis{"knots.segments", 4, 5, 2};
  std::vector<std::pair<int, int>> heard;
  const SweepResult r = sweep(loadScenario(kPaper), kPaper, spec, [&](int done, int total) {
    heard.push_back({done, total});
  });
  EXPECT_EQ(heard, (std::vector<std::pair<int, int>>{{1, 4}, {2, 4}, {3, 4}, {4, 4}}));
  EXPECT_EQ(r.row(0, 0, 1), json({{"error", kPaper + ": knots.s = 0.5 must be at least 1"}}));
  EXPECT_EQ(r.row(0, 1, 1), compareRows("cubic", "knots.s=1", "knots.segments=5").front());
}

TEST(Sweep2d, TheMinimumIsTheSmallestFiniteMetricFirstInRowOrder) {
  const SweepResult r = sweep(loadScenario(kPaper), kPaper, twoKeys({Method::Cubic}));
  const std::optional<SweepMinimum> least = sweepMinimum(r, 0, "max_path_error_cm");
  ASSERT_TRUE(least);
  for (size_t i = 0; i < 2; ++i)
    for (size_t j = 0; j < 3; ++j)
      EXPECT_LE(least->value, metricValue(r.row(0, i, j), "max_path_error_cm"));
  EXPECT_EQ(least->value, metricValue(r.row(0, least->i, least->j), "max_path_error_cm"));
}

TEST(Sweep2d, TheSecondKeyHasTheFirstKeysRulesAndMustDiffer) {
  const Scenario base = loadScenario(kPaper);
  const auto refusal = [&](SweepAxis second) {
    SweepSpec spec{"knots.s", 1, 2, 2, {Method::Linear}};
    spec.second = second;
    return errorOf([&] { sweep(base, kPaper, spec); });
  };
  EXPECT_EQ(refusal({"knots.s", 1, 2, 2}),
            "knots.s is swept twice: --param2 must name another key than --param");
  EXPECT_EQ(refusal({"knots.segments", 2, 4, 0}),
            "sweep steps2 = 0 must be an integer from 2 to 1001");
  EXPECT_EQ(refusal({"knots.segments", 2, NAN, 3}),
            "knots.segments from 2 to nan: the ends must be finite numbers");
  EXPECT_EQ(refusal({"planner.method", 1, 2, 3}),
            "planner.method = \"linear+overlapped\": the swept key must be a number");
  EXPECT_EQ(refusal({"knots.foo", 1, 2, 3}),
            kPaper + ": knots.foo: unknown key (known: error, mode, s, segments, tolerance_cm)");
}

TEST(Sweep2d, TheWorkOfAllPointsIsBoundedBeforeAnyIsPlanned) {
  SweepSpec spec{"knots.s", 1, 5, 41, {Method::Cubic, Method::Lspb}};
  spec.second = SweepAxis{"knots.segments", 2, 20, 30};
  spec.maxWork = 1e6;
  // 41 × 30 points, each at most the costlier corner's 2 × (21 + 3173): refused before planning.
  EXPECT_EQ(errorOf([&] { sweep(loadScenario(kPaper), kPaper, spec); }),
            "sweep of knots.s from 1 to 5 and knots.segments from 2 to 20: 41 × 30 values × 6388 "
            "knots and samples at knots.s = 1, knots.segments = 20 (2 methods × (21 knots + 3173 "
            "samples)) is about 7.85724e+06, more than the 1e+06 knots and servo samples TrajLab "
            "plans in one sweep or optimisation (fewer values or methods, or a narrower range)");
  // A point is named by both keys, as the running bound's message names it.
  const Scenario paper = loadScenario(kPaper);
  const SweptKey s(paper, kPaper, "knots.s", 1), n(paper, kPaper, "knots.segments", 2);
  EXPECT_EQ(n.heldWith(s, 2.5).pointText(9), "knots.s = 2.5, knots.segments = 9");
  EXPECT_EQ(n.heldWith(s, 2.5).scenarioAt(9).knots.s, 2.5);
  EXPECT_EQ(n.heldWith(s, 2.5).scenarioAt(9).knots.segments, 9);
}

}  // namespace
}  // namespace trajlab
