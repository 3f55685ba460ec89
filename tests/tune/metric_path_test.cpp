// Metric key paths: the numbers of a compare --json row, resolved as --set resolves keys, and
// the exact errors for paths that name nothing or no number.

#include <gtest/gtest.h>
#include <algorithm>
#include <nlohmann/json.hpp>

#include "io/comparison_file.h"
#include "metrics/metric_columns.h"
#include "pipeline/compare.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method.h"
#include "scenario/scenario_file.h"
#include "support/cli_run.h"
#include "support/error_of.h"
#include "tune/metric_path.h"

namespace trajlab {
namespace {

using json = nlohmann::ordered_json;

// The paper example's row for one method.
json paperRow(Method method) {
  const PreparedScenario prepared = prepare(loadScenario(kPaper));
  return metricsJson(compareMethods(prepared, {method}).front().result->metrics);
}

TEST(MetricPath, KnownMetricsAreEveryNumberOfARowButTheImpulses) {
  const std::vector<std::string>& known = knownMetrics();
  // Every number of the schema: a per-method column once, a per-joint one for each joint; no
  // list (the impulses, the continuity per knot).
  std::size_t numbers = 0;
  for (const MetricColumn& c : metricColumns())
    if (c.kind != MetricKind::List) numbers += c.scope == MetricScope::PerJoint ? 2 : 1;
  EXPECT_EQ(known.size(), numbers);
  EXPECT_EQ(known.front(), "duration_s");
  EXPECT_EQ(known[1], "max_path_error_cm");
  EXPECT_EQ(known.back(), "fit_limits.cycle_time_change_s");  // where robot.limits is set
  const auto has = [&](const char* key) {
    return std::find(known.begin(), known.end(), key) != known.end();
  };
  for (const char* key : {"geometric.max_path_error_cm", "geometric.joints.0.max_path_error_deg",
                          "joints.0.max_path_error_deg", "joints.0.impulse_count",
                          "joints.1.max_jerk_deg_s3", "continuity_counts.C0"})
    EXPECT_TRUE(has(key)) << key;
  for (const char* key : {"joints.0.impulses", "continuity", "joints.2.max_vel_deg_s"})
    EXPECT_FALSE(has(key)) << key;
}

TEST(MetricPath, ResolvesKeysAndIndicesAgainstARow) {
  const json row = paperRow(Method::Lspb);
  EXPECT_EQ(metricValue(row, "max_path_error_cm"), row["max_path_error_cm"].get<double>());
  EXPECT_EQ(metricValue(row, "geometric.max_path_error_cm"),
            row["geometric"]["max_path_error_cm"].get<double>());
  EXPECT_EQ(metricValue(row, "joints.1.max_acc_deg_s2"),
            row["joints"][1]["max_acc_deg_s2"].get<double>());
  // Leading zeros in an index, as --set takes them.
  EXPECT_EQ(metricValue(row, "joints.01.max_acc_deg_s2"),
            row["joints"][1]["max_acc_deg_s2"].get<double>());
  EXPECT_EQ(findKeyPath(row, "joints.2"), nullptr);
  EXPECT_EQ(findKeyPath(row, "joints..0"), nullptr);
  EXPECT_EQ(findKeyPath(row, "duration_s.0"), nullptr);
}

TEST(MetricPath, UnknownPathsNameAFewKnownOnes) {
  EXPECT_EQ(errorOf([] { checkMetric("max_err"); }),
            "unknown metric 'max_err' (known: max_path_error_cm, mean_path_error_cm, "
            "geometric.max_path_error_cm, …)");
  EXPECT_EQ(errorOf([] { checkMetric("joints.2.max_acc_deg_s2"); }),
            "unknown metric 'joints.2.max_acc_deg_s2' (known: joints.0.max_acc_deg_s2, "
            "joints.1.max_acc_deg_s2)");
  EXPECT_EQ(errorOf([] { checkMetric("max_path_error_deg"); }),
            "unknown metric 'max_path_error_deg' (known: geometric.joints.0.max_path_error_deg, "
            "geometric.joints.1.max_path_error_deg, joints.0.max_path_error_deg, …)");
  EXPECT_EQ(errorOf([] { checkMetric("joints.0.impulses.0.t"); }),
            "unknown metric 'joints.0.impulses.0.t' (known: max_path_error_cm, "
            "mean_path_error_cm, geometric.max_path_error_cm, …)");
}

TEST(MetricPath, PathsToANonNumberSayWhatIsThere) {
  EXPECT_EQ(errorOf([] { checkMetric("geometric"); }),
            "metric 'geometric' is not a number: it holds geometric.max_path_error_cm, "
            "geometric.mean_path_error_cm, geometric.joints.0.max_path_error_deg, …");
  EXPECT_EQ(errorOf([] { checkMetric("joints.1"); }),
            "metric 'joints.1' is not a number: it holds joints.1.max_path_error_deg, "
            "joints.1.mean_path_error_deg, joints.1.max_vel_deg_s, …");
  EXPECT_EQ(errorOf([] { checkMetric("continuity"); }),
            "metric 'continuity' is not a number: it is []");
  const json row = paperRow(Method::Lspb);
  EXPECT_EQ(errorOf([&] { metricValue(row, "joints.0.impulses"); }),
            "metric 'joints.0.impulses' is not a number: it is []");
}

}  // namespace
}  // namespace trajlab
