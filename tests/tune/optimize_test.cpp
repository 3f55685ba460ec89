// The optimiser: a known interior minimum found within the tolerance, limits respected, integer
// keys searched on integers, and the exact errors.

#include <gtest/gtest.h>

#include <cmath>

#include "plan/method.h"
#include "scenario/scenario_file.h"
#include "support/cli_run.h"
#include "support/error_of.h"
#include "tune/metric_path.h"
#include "tune/optimize.h"
#include "tune/sweep.h"
#include "scenario/scenario.h"

namespace trajlab {
namespace {

// The metric at every value of a dense sweep of one method: (value, metric) pairs.
std::vector<std::pair<double, double>> dense(const std::string& key, double from, double to,
                                             int steps, Method method, const std::string& metric) {
  const SweepResult r = sweep(loadScenario(kPaper), kPaper, {key, from, to, steps, {method}});
  std::vector<std::pair<double, double>> out;
  for (size_t v = 0; v < r.values.size(); ++v)
    out.push_back({r.values[v], metricValue(r.methods[0].rows[v], metric)});
  return out;
}

// 3-3…3's maximum Cartesian path error on the paper example falls with s and rises again: an
// interior minimum near s = 3.15.
TEST(Optimize, FindsTheInteriorMinimumADenseSweepShows) {
  const auto points = dense("knots.s", 1, 6, 201, Method::Cubic, "max_path_error_cm");
  const auto best = *std::min_element(points.begin(), points.end(),
                                      [](auto& a, auto& b) { return a.second < b.second; });
  ASSERT_GT(best.first, 1.5);  // interior
  ASSERT_LT(best.first, 5.5);

  const OptimizeResult r = optimize(loadScenario(kPaper), kPaper, {"knots.s", 1, 6, Method::Cubic});
  EXPECT_NEAR(r.bestValue, best.first, 5.0 / 200);  // within the dense grid's spacing
  EXPECT_LE(r.objective, best.second + 1e-12);
  // Bracketed to the tolerance, the answer inside, within the evaluation bound.
  EXPECT_LE(r.bracketHi - r.bracketLo, kOptimizeRelativeTolerance * 5);
  EXPECT_GE(r.bestValue, r.bracketLo - kOptimizeRelativeTolerance * 5);
  EXPECT_LE(r.bestValue, r.bracketHi + kOptimizeRelativeTolerance * 5);
  EXPECT_EQ(r.scanned, kOptimizeScanValues);
  EXPECT_LE(r.evaluations, kOptimizeScanValues + kOptimizeMaxRefineEvaluations);
  EXPECT_TRUE(r.limits.empty());
  // The objective is the metric at the value found, as a sweep there gives it.
  const auto at = dense("knots.s", r.bestValue, r.bestValue, 2, Method::Cubic, "max_path_error_cm");
  EXPECT_EQ(at[0].second, r.objective);
}

TEST(Optimize, TheAnswerMeetsEveryLimit) {
  const Scenario base = loadScenario(kPaper);
  const OptimizeResult free = optimize(base, kPaper, {"knots.s", 1, 6, Method::Cubic});
  // The free optimum's acceleration is above 700 deg/s²: the limit moves the answer.
  const OptimizeSpec spec{"knots.s",
                          1,
                          6,
                          Method::Cubic,
                          "max_path_error_cm",
                          {{"joints.1.max_acc_deg_s2", 700}, {"max_path_error_cm", 0.7}}};
  const OptimizeResult r = optimize(base, kPaper, spec);
  ASSERT_EQ(r.limits.size(), 2u);
  EXPECT_EQ(r.limits[0].limit.metric, "joints.1.max_acc_deg_s2");
  EXPECT_LE(r.limits[0].value, 700);
  EXPECT_GT(r.limits[0].value, 699);  // on the limit: the error would fall beyond it
  EXPECT_LE(r.limits[1].value, 0.7);
  EXPECT_EQ(r.limits[1].value, r.objective);
  EXPECT_GT(r.objective, free.objective);
  EXPECT_NE(r.bestValue, free.bestValue);
  EXPECT_EQ(optimizeJson(r).dump(),
            "{\"param\":\"knots.s\",\"best_value\":" + nlohmann::json(r.bestValue).dump() +
                ",\"objective\":" + nlohmann::json(r.objective).dump() +
                ",\"constraints\":[{\"metric\":\"joints.1.max_acc_deg_s2\",\"limit\":700.0,"
                "\"value\":" +
                nlohmann::json(r.limits[0].value).dump() +
                "},{\"metric\":\"max_path_error_cm\",\"limit\":0.7,\"value\":" +
                nlohmann::json(r.limits[1].value).dump() +
                "}],\"evaluations\":" + std::to_string(r.evaluations) + "}");
}

TEST(Optimize, AnImpossibleLimitNamesTheLeastViolatingValue) {
  EXPECT_EQ(errorOf([] {
              optimize(loadScenario(kPaper), kPaper,
                       {"knots.s",
                        1,
                        6,
                        Method::Cubic,
                        "max_path_error_cm",
                        {{"joints.1.max_acc_deg_s2", 10}}});
            }),
            "no value of knots.s from 1 to 6 meets joints.1.max_acc_deg_s2 <= 10 for method "
            "'cubic' (21 values tried); the least violating is knots.s = 1: "
            "joints.1.max_acc_deg_s2 = 273.959");
}

TEST(Optimize, AFewIntegersAreEachPlanned) {
  const auto points = dense("knots.segments", 3, 12, 10, Method::Lspb, "mean_path_error_cm");
  const auto best = *std::min_element(points.begin(), points.end(),
                                      [](auto& a, auto& b) { return a.second < b.second; });
  const OptimizeResult r =
      optimize(loadScenario(kPaper), kPaper,
               {"knots.segments", 2.5, 12.5, Method::Lspb, "mean_path_error_cm"});
  EXPECT_TRUE(r.integer);
  EXPECT_EQ(r.bestValue, best.first);
  EXPECT_EQ(r.objective, best.second);
  EXPECT_EQ(r.evaluations, 10);
  EXPECT_EQ(r.scanned, 10);
  EXPECT_EQ(optimizeJson(r)["best_value"].dump(), std::to_string(int(best.first)));
}

TEST(Optimize, ManyIntegersAreScannedThenRefinedOnIntegers) {
  const OptimizeResult r =
      optimize(loadScenario(kPaper), kPaper, {"knots.segments", 3, 403, Method::Linear});
  EXPECT_TRUE(r.integer);
  EXPECT_EQ(r.bestValue, std::round(r.bestValue));
  EXPECT_EQ(r.scanned, kOptimizeScanValues);
  EXPECT_GT(r.evaluations, r.scanned);
  EXPECT_LE(r.evaluations, kOptimizeScanValues + kOptimizeMaxRefineEvaluations);
  EXPECT_LE(r.bracketHi - r.bracketLo, 3);
}

TEST(Optimize, BadSpecsAreRefused) {
  const Scenario base = loadScenario(kPaper);
  const auto refusal = [&](OptimizeSpec spec) {
    return errorOf([&] { optimize(base, kPaper, spec); });
  };
  EXPECT_EQ(refusal({"knots.s", 6, 1, Method::Cubic}),
            "knots.s from 6 to 1: the lower end must be below the upper one");
  EXPECT_EQ(refusal({"knots.s", 2, 2, Method::Cubic}),
            "knots.s from 2 to 2: the lower end must be below the upper one");
  EXPECT_EQ(refusal({"knots.s", NAN, 2, Method::Cubic}),
            "knots.s from nan to 2: the ends must be finite numbers");
  EXPECT_EQ(refusal({"knots.s", 1, 2, Method::Cubic, "max_err"}),
            "unknown metric 'max_err' (known: max_path_error_cm, mean_path_error_cm, "
            "geometric.max_path_error_cm, …)");
  EXPECT_EQ(refusal({"knots.s", 1, 2, Method::Cubic, "max_path_error_cm", {{"geometric", 1}}}),
            "metric 'geometric' is not a number: it holds geometric.max_path_error_cm, "
            "geometric.mean_path_error_cm, geometric.joints.0.max_path_error_deg, …");
  EXPECT_EQ(
      refusal({"knots.s", 1, 2, Method::Cubic, "max_path_error_cm", {{"max_path_error_cm", NAN}}}),
      "limit max_path_error_cm <= nan: the limit must be a finite number");
  EXPECT_EQ(refusal({"knots.segments", 2.2, 2.8, Method::Cubic}),
            "no integer value of knots.segments from 2.2 to 2.8");
  EXPECT_EQ(refusal({"knots.foo", 1, 2, Method::Cubic}),
            kPaper + ": knots.foo: unknown key (known: error, mode, s, segments, tolerance_cm)");
  EXPECT_EQ(
      refusal({"knots.segments", 1, 2, Method::Block434}),
      "method 'block-434' cannot run at any value of knots.segments from 1 to 2 (2 values tried): "
      "method 'block-434' needs at least 3 knot segments, got 1");
}

}  // namespace
}  // namespace trajlab
