// The metric columns' schema (metrics/metric_columns.h) is complete and consistent: every column
// is where its key path says in the JSON row, each table names columns that have what it shows,
// and each of the paper's eight Table 2 columns is some column's.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "io/comparison_file.h"
#include "metrics/metric_columns.h"
#include "tune/metric_path.h"

namespace trajlab {
namespace {

// The key path of `column` for joint `joint`, as a sweep names it.
std::string keyPath(const MetricColumn& column, int joint) {
  std::string key(column.key);
  if (const size_t at = key.find('#'); at != std::string::npos)
    key.replace(at, 1, std::to_string(joint));
  return key;
}

TEST(MetricColumns, EveryColumnIsAtItsKeyPathInTheJsonRow) {
  Metrics m;
  m.joints[1].impulseCount = 3;
  // Without limits checked the rate-limit columns are absent; with one, every column is there.
  for (MetricId id : kLimitColumns)
    EXPECT_EQ(findKeyPath(metricsJson(m), std::string(metricColumn(id).key)), nullptr);
  m.limitChecks.push_back({1, RateKind::Acceleration, 2, 1, false, {}});
  const nlohmann::ordered_json row = metricsJson(m);
  for (const MetricColumn& column : metricColumns()) {
    const bool perJoint = column.scope == MetricScope::PerJoint;
    EXPECT_EQ(column.key.find('#') != std::string_view::npos, perJoint) << column.key;
    for (int j = 0; j < (perJoint ? kJoints : 1); ++j) {
      const nlohmann::ordered_json* value = findKeyPath(row, keyPath(column, j));
      ASSERT_NE(value, nullptr) << keyPath(column, j);
      EXPECT_EQ(value->is_array(), column.kind == MetricKind::List) << column.key;
      if (column.kind != MetricKind::List) {
        EXPECT_EQ(value->get<double>(), columnValue(column, m, j)) << column.key;
      }
    }
  }
}

TEST(MetricColumns, EachTableShowsColumnsThatHaveWhatItNeeds) {
  std::set<std::string_view> csvNames;
  for (MetricId id : kCsvColumns) {
    EXPECT_FALSE(metricColumn(id).csv.empty()) << metricColumn(id).key;
    EXPECT_TRUE(csvNames.insert(metricColumn(id).csv).second) << metricColumn(id).csv;
  }
  for (const auto& table :
       {std::span<const MetricId>(kCsvColumns), std::span<const MetricId>(kTable2Columns),
        std::span<const MetricId>(kBeyondTable2Columns), std::span<const MetricId>(kWindowColumns),
        std::span<const MetricId>(kRankedColumns)})
    for (MetricId id : table) {
      const MetricColumn& column = metricColumn(id);
      EXPECT_NE(column.kind, MetricKind::List) << column.key;
      EXPECT_FALSE(column.label.empty()) << column.key;
      EXPECT_FALSE(column.windowLabel.empty()) << column.key;
      EXPECT_EQ(column.unit.empty(), column.kind == MetricKind::Count) << column.key;
    }
}

TEST(MetricColumns, ThePapersColumnsAreEachOnce) {
  std::multiset<int> paper;
  for (const MetricColumn& column : metricColumns())
    if (column.paperColumn) paper.insert(column.paperColumn);
  EXPECT_EQ(paper, (std::multiset<int>{1, 2, 3, 4, 5, 6, 7, 8}));
  for (MetricId id : kTable2Columns) EXPECT_NE(metricColumn(id).paperColumn, 0);
}

TEST(MetricColumns, AGeometricTwinMeasuresTheSameInTheSameUnit) {
  for (const MetricColumn& column : metricColumns()) {
    const MetricColumn& twin = metricColumn(column.geometric);
    EXPECT_EQ(twin.unit, column.unit) << column.key;
    EXPECT_EQ(twin.scope, column.scope) << column.key;
    EXPECT_EQ(twin.geometric, twin.id) << twin.key;  // a twin is its own
  }
}

TEST(MetricColumns, HeadersAndUnits) {
  EXPECT_EQ(columnHeader(metricColumn(MetricId::MaxAcc)), "max acc [deg/s²]");
  EXPECT_EQ(columnHeader(metricColumn(MetricId::ImpulseCount)), "impulses");
  EXPECT_EQ(unitSymbol(metricColumn(MetricId::MaxAcc)), "°/s²");
  EXPECT_EQ(unitSymbol(metricColumn(MetricId::CartesianErrorMax)), "cm");
}

}  // namespace
}  // namespace trajlab
