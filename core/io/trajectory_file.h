#pragma once
// Trajectory files, exactly as `trajlab-cli plan --out` writes them:
// .csv: header t,q1,q2,dq1,dq2,ddq1,ddq2,x,y; one row per servo sample; SI; full double precision.
// .json: {"scenario": name, "method": id, "servo_period", "knots": [...], "pieces": [{"t0",
//         "duration", "degree", "segment", "block", "coefficients": [[…joint 1…], […joint 2…]]},
//         …], "samples": {"t": […], "q1": […], …}}.

#include <string>

#include "pipeline/plan_result.h"

namespace trajlab {

// The CSV header line (with its newline) and one sample's row (appended, with its newline).
constexpr const char* kTrajectoryCsvHeader = "t,q1,q2,dq1,dq2,ddq1,ddq2,x,y\n";
void appendCsvRow(std::string& text, const Sample& sample);

std::string trajectoryCsv(const PlanResult& result);
std::string trajectoryJson(const PreparedScenario& prepared, const PlanResult& result);

// Chooses the format by the extension (.csv or .json) and writes atomically.
// Throws Error "FILE: unknown trajectory format '.txt' (use .csv or .json)" or a write error.
void saveTrajectory(const std::string& file, const PreparedScenario& prepared,
                    const PlanResult& result);

}  // namespace trajlab
