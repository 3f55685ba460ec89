#pragma once
// Trajectory files, exactly as `trajlab-cli plan --out` writes them:
// .csv: header t,q1,q2,dq1,dq2,ddq1,ddq2,x,y; one row per servo sample; SI; full double precision.
// .json: {"scenario": name, "method": id, "servo_period", "knots": [...], "pieces": [{"t0",
//         "duration", "degree", "segment", "block", "coefficients": [[…joint 1…], […joint 2…]]},
//         …], "samples": {"t": […], "q1": […], …}}.
// Several methods at once (`plan --methods`, the window's Export of every shown method), each file
// beginning with its metadata (io/export_meta.h):
// .csv:  "# key: value" lines, then the long format: header method,t,q1,…,y and per method its
//        rows, each row that method's CSV row with the method's id in front.
// .json: {"meta": {…}, "methods": [the single-method JSON of each, in order]}.

#include <string>
#include <vector>

#include "pipeline/plan_result.h"

namespace trajlab {

struct PreparedScenario;

// The CSV header line (with its newline) and one sample's row (appended, with its newline).
constexpr const char* kTrajectoryCsvHeader = "t,q1,q2,dq1,dq2,ddq1,ddq2,x,y\n";
void appendCsvRow(std::string& text, const Sample& sample);
// The longest CSV row: 9 numbers of at most 24 characters (the shortest exact form of a double is
// at most that long: -2.2250738585072014e-308), 8 commas and the newline [bytes].
constexpr double kMaxTrajectoryCsvRowBytes = 9 * 24 + 8 + 1;

// Throws Error "lspb: q1 = nan at t = 0.5 s is not finite; TrajLab writes finite numbers only"
// (io/finite_values.h) for a sample with a NaN or an infinity; `method` names it.
void requireFiniteSample(const Sample& sample, Method method);

// The file's text. Throws Error, as requireFiniteSample, for a result with a NaN or an infinity
// anywhere (samples, and for JSON the knots and pieces).
std::string trajectoryCsv(const PlanResult& result);
std::string trajectoryJson(const PreparedScenario& prepared, const PlanResult& result);

// Chooses the format by the extension (.csv or .json) and writes atomically.
// Throws Error "FILE: unknown trajectory format '.txt' (use .csv or .json)" or a write error.
void saveTrajectory(const std::string& file, const PreparedScenario& prepared,
                    const PlanResult& result);

struct ExportMeta;

// The long-format CSV header line (with its newline).
constexpr const char* kTrajectoriesCsvHeader = "method,t,q1,q2,dq1,dq2,ddq1,ddq2,x,y\n";

// The several methods' file texts, `meta` first. Throws Error as trajectoryCsv does.
std::string trajectoriesCsv(const ExportMeta& meta, const std::vector<const PlanResult*>& results);
std::string trajectoriesJson(const ExportMeta& meta, const PreparedScenario& prepared,
                             const std::vector<const PlanResult*>& results);

// As saveTrajectory, for several methods.
void saveTrajectories(const std::string& file, const ExportMeta& meta,
                      const PreparedScenario& prepared,
                      const std::vector<const PlanResult*>& results);

}  // namespace trajlab
