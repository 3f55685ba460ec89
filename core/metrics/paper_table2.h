#pragma once
// The paper's own Table 2 (joint θ2, the Fig. 6 example), to show beside TrajLab's values, and
// TrajLab's deviation from it cell by cell. The rows are the methods' descriptors' (plan/method.h,
// PaperRow).

#include <optional>

#include "plan/method_info.h"

namespace trajlab {

struct MetricColumn;
struct Metrics;

// The paper's row for a method, or empty for the methods it does not list.
std::optional<PaperRow> paperTable2(Method method);

// How far TrajLab's value of a Table 2 cell lies from the paper's printed one.
struct PaperDeviation {
  bool oursImpulse = false;   // TrajLab's cell is δ(t) (`ours` is its finite part)
  bool paperImpulse = false;  // the paper prints δ(t) (`paper` is NaN)
  double ours = 0;            // TrajLab's value, in the column's unit (deg, cm, deg/s, deg/s²)
  double paper = 0;           // the paper's value, same unit; NaN where it prints δ(t)
  double difference = 0;      // ours − paper; NaN where the paper prints δ(t)
  double relative = 0;        // (ours − paper) / paper; NaN where the paper prints δ(t)
};

// The bands a deviation falls in, as `trajlab-cli compare --paper` counts them.
inline constexpr double kPaperClose = 0.05;  // within 5 %: agrees
inline constexpr double kPaperNear = 0.15;   // within 15 %: near

// Joint `joint`'s value of `column` in `metrics` against the paper's row of `method`; empty when
// the paper has no row for the method or no column for the metric.
std::optional<PaperDeviation> paperDeviation(const MetricColumn& column, const Metrics& metrics,
                                             int joint, Method method);

}  // namespace trajlab
