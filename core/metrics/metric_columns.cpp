#include "metrics/metric_columns.h"

#include <algorithm>
#include <array>
#include <limits>

#include "common/error.h"
#include "common/vec2.h"
#include "metrics/paper_table2.h"
#include "plan/method_info.h"

namespace trajlab {

namespace {

// The list, expanded: a MetricColumn per line, its value a function of (m, j).
#define TRAJLAB_METRIC_COLUMN(id, key, kind, scope, scale, unit, csv, label, windowLabel,   \
                              decimals, windowDecimals, impulsive, geometric, paper, value) \
  MetricColumn{                                                                             \
      MetricId::id,                                                                         \
      key,                                                                                  \
      MetricKind::kind,                                                                     \
      MetricScope::scope,                                                                   \
      MetricScale::scale,                                                                   \
      unit,                                                                                 \
      csv,                                                                                  \
      label,                                                                                \
      windowLabel,                                                                          \
      decimals,                                                                             \
      windowDecimals,                                                                       \
      impulsive,                                                                            \
      MetricId::geometric,                                                                  \
      paper,                                                                                \
      []([[maybe_unused]] const Metrics& m, [[maybe_unused]] int j) -> double { return value; }},
constexpr MetricColumn kColumns[] = {TRAJLAB_METRIC_COLUMNS(TRAJLAB_METRIC_COLUMN)};
#undef TRAJLAB_METRIC_COLUMN

// Each column at its id's place (the ids are the list's order).
constexpr bool idsInOrder() {
  for (std::size_t i = 0; i < std::size(kColumns); ++i)
    if (static_cast<std::size_t>(kColumns[i].id) != i) return false;
  return true;
}
static_assert(idsInOrder());

}  // namespace

double fitValue(const Metrics& m, bool cycleTime) {
  const LimitFit fit = fitLimits(m);
  if (!fit.possible) return std::numeric_limits<double>::infinity();
  return cycleTime ? fit.cycleTimeChange : fit.scale;
}

std::span<const MetricColumn> metricColumns() {
  return kColumns;
}

const MetricColumn& metricColumn(MetricId id) {
  return kColumns[static_cast<std::size_t>(id)];
}

bool columnApplies(const MetricColumn& column, const Metrics& m) {
  const bool limitColumn = std::find(std::begin(kLimitColumns), std::end(kLimitColumns),
                                     column.id) != std::end(kLimitColumns);
  return !limitColumn || !m.limitChecks.empty();
}

double columnValue(const MetricColumn& column, const Metrics& m, int joint) {
  const double value = column.value(m, joint);
  switch (column.scale) {
    case MetricScale::RadToDeg:
      return radToDeg(value);
    case MetricScale::MToCm:
      return 100.0 * value;
    case MetricScale::None:
      break;
  }
  return value;
}

bool isImpulse(const MetricColumn& column, const Metrics& m, int joint) {
  return column.impulsive && m.joints[joint].impulseCount != 0;
}

std::string columnHeader(const MetricColumn& column) {
  return std::string(column.label) +
         (column.unit.empty() ? std::string() : " [" + std::string(column.unit) + "]");
}

std::string unitSymbol(const MetricColumn& column) {
  std::string unit(column.unit);
  if (unit.starts_with("deg")) unit.replace(0, 3, "°");
  return unit;
}

std::optional<double> paperValue(const MetricColumn& column, const PaperRow& row) {
  // The paper's columns as printed: max and mean path error (deg, cm), max and mean velocity,
  // max and mean acceleration.
  switch (column.paperColumn) {
    case 1:
      return row.maxPathErrorDeg;
    case 2:
      return row.maxPathErrorCm;
    case 3:
      return row.meanPathErrorDeg;
    case 4:
      return row.meanPathErrorCm;
    case 5:
      return row.maxVelDegS;
    case 6:
      return row.meanVelDegS;
    case 7:
      return row.maxAccDegS2;
    case 8:
      return row.meanAccDegS2;
  }
  throw Error("metric '" + std::string(column.key) + "' has no column in the paper's Table 2");
}

}  // namespace trajlab
