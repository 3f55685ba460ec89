#pragma once
// Metrics named by key paths: a metric is the key path of a number in a `compare --json` method
// row (io/comparison_file.h: metricsJson), parts joined by dots and array indices written as
// numbers, as --set writes scenario keys: "max_path_error_cm", "geometric.max_path_error_cm",
// "joints.1.max_acc_deg_s2" (joints.0 is θ1, joints.1 is θ2). Units are the row's (deg, cm, s).

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace trajlab {

// The value at `path` below `root`, or nullptr when there is none. A part of digits indexes an
// array (leading zeros allowed, as --set takes them), any other part names an object's key.
const nlohmann::ordered_json* findKeyPath(const nlohmann::ordered_json& root,
                                          const std::string& path);

// Every metric a row has, in the row's order: the paths of its numbers (duration_s,
// max_path_error_cm, …, joints.1.max_jerk_deg_s3, then limits_exceeded_count and fit_limits.…,
// which a row has where its scenario sets robot.limits). Velocity jumps (joints.N.impulses) and
// the limits exceeded (limits_exceeded), whose count varies from row to row, are not among them.
const std::vector<std::string>& knownMetrics();

// Throws Error unless `path` is one of knownMetrics():
//   "unknown metric 'max_err' (known: max_path_error_cm, mean_path_error_cm,
//   geometric.max_path_error_cm, …)" (the known paths ending like `path` when there are any, else
//   the Cartesian path errors), or
//   "metric 'geometric' is not a number: it holds geometric.max_path_error_cm,
//   geometric.mean_path_error_cm, geometric.joints.0.max_path_error_deg, …",
//   "metric 'continuity' is not a number: it is []".
void checkMetric(const std::string& path);

// The unit of metric `path` as the files write it ("cm", "deg/s²", "s"; "" for a count or a path
// that names no metric column, metrics/metric_columns.h).
std::string metricUnit(const std::string& path);

// The metric `path` of a method row (deg, cm, s as the row). Throws Error as checkMetric() does,
// and for a rate-limit metric (limits_exceeded_count, fit_limits.…) that the row lacks (its
// scenario sets no robot.limits); a fit that is null (no time scale fits) is +∞.
double metricValue(const nlohmann::ordered_json& row, const std::string& path);

}  // namespace trajlab
