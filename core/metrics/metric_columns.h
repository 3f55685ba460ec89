#pragma once
// Table 2's measures as columns, in ONE list (TRAJLAB_METRIC_COLUMNS, in the manner of MuJoCo's
// mjxmacro.h): from it are generated the JSON of a method row (io/comparison_file.h), the CSV
// file, the CLI and Markdown tables (io/comparison_markdown.h, `trajlab-cli compare`), the metrics
// a sweep or an optimisation names (tune/metric_path.h: the row's number paths) and the window's
// Table 2 (ui/compare/comparison_model.h). A column is listed once, in the order of the JSON row;
// the tables below pick their columns from it, in their own order.
//
// To add a metric: its line in TRAJLAB_METRIC_COLUMNS (and its value in Metrics), then its id in
// the tables that show it (kCsvColumns, kTable2Columns, kBeyondTable2Columns, kWindowColumns).

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "metrics/limit_fit.h"
#include "metrics/metrics.h"
#include "plan/method_info.h"

namespace trajlab {

struct PaperRow;

// How a column's value is kept in a method row.
enum class MetricKind {
  Real,   // a number [the column's unit]
  Count,  // a whole number (an integer in the JSON)
  List,   // a list per knot or jump, in the JSON alone (null when the metrics keep counts alone)
};

// One value per method, or one per joint ("#" in the key path: the joint's index, 0 is θ1).
enum class MetricScope { PerMethod, PerJoint };

// From the SI value kept in Metrics to the files' and tables' unit.
enum class MetricScale { None, RadToDeg, MToCm };

// X(id, key path, kind, scope, scale, unit, CSV name, label, window label, decimals, window
//   decimals, impulsive, geometric twin, paper column, value)
//   key path     the JSON key path in a method row ("joints.#.max_vel_deg_s"); a sweep names the
//                metric so, "#" replaced by the joint's index
//   unit         of the files and the CLI tables (deg, cm, s, deg/s…); "" for a count
//   CSV name     the CSV header's column
//   label        the CLI and Markdown tables' header without the unit ("max err")
//   window label the window's header without the unit ("path err\nmax")
//   decimals     in the CLI and Markdown tables; window decimals: in the window's Table 2
//   impulsive    shown as δ(t) where the joint's velocity jumps (an impulse has no finite value)
//   geometric    the same measure under the geometric path error (the column itself if none)
//   paper column the column of the paper's Table 2 (1–8, as printed), 0 for none
//   value        the SI value of Metrics m for joint j (0 for a list)
// The rate-limit columns (kLimitColumns) are in a row only when its scenario sets robot.limits.
#define TRAJLAB_METRIC_COLUMNS(X)                                                                  \
  X(Duration, "duration_s", Real, PerMethod, None, "s", "duration_s", "duration", "duration", 4,   \
    3, false, Duration, 0, m.duration)                                                             \
  X(CartesianErrorMax, "max_path_error_cm", Real, PerMethod, MToCm, "cm", "max_path_error_cm",     \
    "max err", "Cartesian\nmax", 3, 3, false, GeometricCartesianErrorMax, 2, m.cartesianError.max) \
  X(CartesianErrorMean, "mean_path_error_cm", Real, PerMethod, MToCm, "cm", "mean_path_error_cm",  \
    "mean err", "Cartesian\nmean", 3, 3, false, GeometricCartesianErrorMean, 4,                    \
    m.cartesianError.mean)                                                                         \
  X(GeometricCartesianErrorMax, "geometric.max_path_error_cm", Real, PerMethod, MToCm, "cm",       \
    "geometric_max_path_error_cm", "geo max", "Cartesian\nmax", 3, 3, false,                       \
    GeometricCartesianErrorMax, 0, m.geometricCartesianError.max)                                  \
  X(GeometricCartesianErrorMean, "geometric.mean_path_error_cm", Real, PerMethod, MToCm, "cm",     \
    "geometric_mean_path_error_cm", "geo mean", "Cartesian\nmean", 3, 3, false,                    \
    GeometricCartesianErrorMean, 0, m.geometricCartesianError.mean)                                \
  X(GeometricPathErrorMax, "geometric.joints.#.max_path_error_deg", Real, PerJoint, RadToDeg,      \
    "deg", "geometric_max_path_error_deg", "geo max", "path err\nmax", 3, 3, false,                \
    GeometricPathErrorMax, 0, m.joints[j].geometricPathError.max)                                  \
  X(GeometricPathErrorMean, "geometric.joints.#.mean_path_error_deg", Real, PerJoint, RadToDeg,    \
    "deg", "geometric_mean_path_error_deg", "geo mean", "path err\nmean", 3, 3, false,             \
    GeometricPathErrorMean, 0, m.joints[j].geometricPathError.mean)                                \
  X(PathErrorMax, "joints.#.max_path_error_deg", Real, PerJoint, RadToDeg, "deg",                  \
    "max_path_error_deg", "max err", "path err\nmax", 3, 3, false, GeometricPathErrorMax, 1,       \
    m.joints[j].pathError.max)                                                                     \
  X(PathErrorMean, "joints.#.mean_path_error_deg", Real, PerJoint, RadToDeg, "deg",                \
    "mean_path_error_deg", "mean err", "path err\nmean", 3, 3, false, GeometricPathErrorMean, 3,   \
    m.joints[j].pathError.mean)                                                                    \
  X(MaxVel, "joints.#.max_vel_deg_s", Real, PerJoint, RadToDeg, "deg/s", "max_vel_deg_s",          \
    "max vel", "max |θ̇|", 2, 1, false, MaxVel, 5, m.joints[j].maxVel)                              \
  X(MeanVel, "joints.#.mean_vel_deg_s", Real, PerJoint, RadToDeg, "deg/s", "mean_vel_deg_s",       \
    "mean vel", "mean |θ̇|", 2, 1, false, MeanVel, 6, m.joints[j].meanVel)                          \
  X(MaxAcc, "joints.#.max_acc_deg_s2", Real, PerJoint, RadToDeg, "deg/s²", "max_acc_deg_s2",       \
    "max acc", "max |θ̈|", 2, 1, true, MaxAcc, 7, m.joints[j].maxAcc)                               \
  X(MeanAcc, "joints.#.mean_acc_deg_s2", Real, PerJoint, RadToDeg, "deg/s²", "mean_acc_deg_s2",    \
    "mean finite acc", "mean finite |θ̈|", 2, 1, false, MeanAcc, 0, m.joints[j].meanAcc)            \
  X(MeanAccInclImpulses, "joints.#.mean_acc_incl_impulses_deg_s2", Real, PerJoint, RadToDeg,       \
    "deg/s²", "mean_acc_incl_impulses_deg_s2", "mean acc", "mean |θ̈| incl. δ", 2, 1, false,        \
    MeanAccInclImpulses, 8, m.joints[j].meanAccInclImpulses)                                       \
  X(Impulses, "joints.#.impulses", List, PerJoint, None, "", "", "velocity jumps",                 \
    "velocity jumps", 0, 0, false, Impulses, 0, 0)                                                 \
  X(ImpulseCount, "joints.#.impulse_count", Count, PerJoint, None, "", "impulses", "impulses",     \
    "impulses\nδ", 0, 0, false, ImpulseCount, 0, static_cast<double>(m.joints[j].impulseCount))    \
  X(MaxJerk, "joints.#.max_jerk_deg_s3", Real, PerJoint, RadToDeg, "deg/s³", "max_jerk_deg_s3",    \
    "max jerk", "max jerk", 0, 0, false, MaxJerk, 0, m.joints[j].maxJerk)                          \
  X(Continuity, "continuity", List, PerMethod, None, "", "", "continuity", "continuity", 0, 0,     \
    false, Continuity, 0, 0)                                                                       \
  X(C0Knots, "continuity_counts.C0", Count, PerMethod, None, "", "", "C0 knots", "C0\nknots", 0,   \
    0, false, C0Knots, 0, static_cast<double>(m.continuityCount[0]))                               \
  X(C1Knots, "continuity_counts.C1", Count, PerMethod, None, "", "", "C1 knots", "C1\nknots", 0,   \
    0, false, C1Knots, 0, static_cast<double>(m.continuityCount[1]))                               \
  X(C2Knots, "continuity_counts.C2", Count, PerMethod, None, "", "", "C2 knots", "C2\nknots", 0,   \
    0, false, C2Knots, 0, static_cast<double>(m.continuityCount[2]))                               \
  X(LimitsExceeded, "limits_exceeded", List, PerMethod, None, "", "", "limits exceeded",           \
    "limits\nexceeded", 0, 0, false, LimitsExceeded, 0, 0)                                         \
  X(LimitsExceededCount, "limits_exceeded_count", Count, PerMethod, None, "", "limits_exceeded",   \
    "limits", "limits\nexceeded", 0, 0, false, LimitsExceededCount, 0,                             \
    static_cast<double>(limitsExceededCount(m)))                                                   \
  X(FitTimeScale, "fit_limits.time_scale", Real, PerMethod, None, "", "fit_time_scale",            \
    "fit scale", "fit\nscale", 4, 3, false, FitTimeScale, 0, fitValue(m, false))                   \
  X(FitCycleTimeChange, "fit_limits.cycle_time_change_s", Real, PerMethod, None, "s",              \
    "fit_cycle_time_change_s", "fit Δt", "fit\nΔt", 4, 3, false, FitCycleTimeChange, 0,            \
    fitValue(m, true))

// The time-scale fit's scale k, or with `cycleTime` its T·k − T [s]; ∞ where no scale fits
// (metrics/limit_fit.h: an impulse, or every limited value zero).
double fitValue(const Metrics& m, bool cycleTime);

// The columns' ids, in the list's order.
enum class MetricId {
#define TRAJLAB_METRIC_ID(id, ...) id,
  TRAJLAB_METRIC_COLUMNS(TRAJLAB_METRIC_ID)
#undef TRAJLAB_METRIC_ID
};

// One column, as TRAJLAB_METRIC_COLUMNS describes it.
struct MetricColumn {
  MetricId id;
  std::string_view key;  // JSON key path, "#" for the joint's index
  MetricKind kind;
  MetricScope scope;
  MetricScale scale;
  std::string_view unit;  // "" for a count or a list
  std::string_view csv;   // "" when not in the CSV
  std::string_view label;
  std::string_view windowLabel;
  int decimals;
  int windowDecimals;
  bool impulsive;
  MetricId geometric;
  int paperColumn;                               // 1–8, 0 for none
  double (*value)(const Metrics& m, int joint);  // SI
};

// Every column, in the JSON row's order.
std::span<const MetricColumn> metricColumns();
const MetricColumn& metricColumn(MetricId id);

// The tables, each its columns in its order.
// The CSV file: a line per method and joint, after id, name and joint, then error.
inline constexpr MetricId kCsvColumns[] = {MetricId::Duration,
                                           MetricId::PathErrorMax,
                                           MetricId::CartesianErrorMax,
                                           MetricId::PathErrorMean,
                                           MetricId::CartesianErrorMean,
                                           MetricId::GeometricPathErrorMax,
                                           MetricId::GeometricCartesianErrorMax,
                                           MetricId::GeometricPathErrorMean,
                                           MetricId::GeometricCartesianErrorMean,
                                           MetricId::MaxVel,
                                           MetricId::MeanVel,
                                           MetricId::MaxAcc,
                                           MetricId::MeanAcc,
                                           MetricId::MeanAccInclImpulses,
                                           MetricId::ImpulseCount,
                                           MetricId::MaxJerk};
// The Table-2-like table of `trajlab-cli compare` and its Markdown: the paper's columns.
inline constexpr MetricId kTable2Columns[] = {
    MetricId::PathErrorMax,  MetricId::CartesianErrorMax,
    MetricId::PathErrorMean, MetricId::CartesianErrorMean,
    MetricId::MaxVel,        MetricId::MeanVel,
    MetricId::MaxAcc,        MetricId::MeanAccInclImpulses};
// `trajlab-cli compare`'s second table, beyond the paper's (then the continuity per knot).
inline constexpr MetricId kBeyondTable2Columns[] = {MetricId::GeometricPathErrorMax,
                                                    MetricId::GeometricCartesianErrorMax,
                                                    MetricId::GeometricPathErrorMean,
                                                    MetricId::GeometricCartesianErrorMean,
                                                    MetricId::MaxJerk,
                                                    MetricId::ImpulseCount};
// The window's Table 2, between the method and the weakest knot (each column shows its geometric
// twin under the geometric error definition).
inline constexpr MetricId kWindowColumns[] = {
    MetricId::PathErrorMax,        MetricId::PathErrorMean, MetricId::CartesianErrorMax,
    MetricId::CartesianErrorMean,  MetricId::MaxVel,        MetricId::MaxAcc,
    MetricId::MeanAccInclImpulses, MetricId::ImpulseCount};
// The columns of the rate limits (robot.limits): in a row, a file and a table only where the
// scenario sets some (columnApplies).
inline constexpr MetricId kLimitColumns[] = {MetricId::LimitsExceeded,
                                             MetricId::LimitsExceededCount, MetricId::FitTimeScale,
                                             MetricId::FitCycleTimeChange};
// The window's ranking chart offers these, the first shown at the start.
inline constexpr MetricId kRankedColumns[] = {MetricId::PathErrorMax, MetricId::PathErrorMean,
                                              MetricId::CartesianErrorMax, MetricId::MaxAcc,
                                              MetricId::ImpulseCount};

// Whether `m` has a value for `column`: a rate-limit column only where limits are checked.
bool columnApplies(const MetricColumn& column, const Metrics& m);

// The value of `column` in Metrics `m` for joint `joint` (ignored by a per-method column), in the
// column's unit (deg, cm…; a count as a number).
double columnValue(const MetricColumn& column, const Metrics& m, int joint);
// Whether the cell is an impulse, δ(t): an impulsive column and a joint whose velocity jumps.
bool isImpulse(const MetricColumn& column, const Metrics& m, int joint);
// The CLI and Markdown tables' header: "max err [deg]", "impulses".
std::string columnHeader(const MetricColumn& column);
// The unit as the window writes it: "°/s²" for "deg/s²".
std::string unitSymbol(const MetricColumn& column);
// The paper's value of `column` in `row` (printed units), empty where the paper prints δ(t).
// The column must have a paper column.
std::optional<double> paperValue(const MetricColumn& column, const PaperRow& row);

}  // namespace trajlab
