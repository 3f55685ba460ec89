#pragma once
// Trajectory files, exactly as `trajlab-cli plan --out` writes them:
// .csv: header t,q1,q2,dq1,dq2,ddq1,ddq2,x,y; one row per servo sample; SI; full double precision.
// .json: {"scenario": name, "method": id, "servo_period", "knots": [...], "pieces": [{"t0",
//         "duration", "degree", "segment", "block", "coefficients": [[…joint 1…], […joint 2…]]},
//         …], "samples": {"t": […], "q1": […], …}}.

#include <string>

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

}  // namespace trajlab
