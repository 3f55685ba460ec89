#pragma once
// The comparison of methods (Table 2) as JSON (as `trajlab-cli compare --json` prints it) and CSV.
// Units in the files: deg, cm, s, as the paper's table.

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "pipeline/compare.h"

namespace trajlab {

// One method's measures as its row of the JSON file, without id and name: duration_s,
// max_path_error_cm, mean_path_error_cm, geometric, joints (each with its impulses and
// impulse_count), continuity (a class per knot) and continuity_counts ({"C0", "C1", "C2"}: knots
// at each class); numbers not checked. Where the scenario sets robot.limits, also
// limits_exceeded (a {"joint", "kind", "largest", "limit", "unit", "first_exceeded_s"} per joint
// and kind above its limit: largest "impulse" for a velocity jump under an acceleration or jerk
// limit, or an acceleration jump under a jerk limit), limits_exceeded_count and fit_limits
// ({"time_scale", "cycle_time_change_s"}, null where no time scale fits: metrics/limit_fit.h). The
// per-knot lists (continuity, impulses) are null when the metrics keep the counts alone
// (Metrics::listed: a long path measured on-line).
nlohmann::ordered_json metricsJson(const Metrics& metrics);

// Whether any outcome's metrics check rate limits (its scenario sets robot.limits): the files and
// tables then have the rate-limit columns (metrics/metric_columns.h: kLimitColumns).
bool anyLimitChecks(const std::vector<MethodOutcome>& outcomes);

// The file's text. Throws Error "lspb: joints[0].max_acc_deg_s2 = nan is not finite; TrajLab writes
// finite numbers only" (io/finite_values.h) when a method's metrics hold a NaN or an infinity (the
// column is named by its JSON path in both formats).
std::string comparisonJson(const std::vector<MethodOutcome>& outcomes);
std::string comparisonCsv(const std::vector<MethodOutcome>& outcomes);
// By extension (.json or .csv), atomically.
void saveComparison(const std::string& file, const std::vector<MethodOutcome>& outcomes);

}  // namespace trajlab
