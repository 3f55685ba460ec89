#pragma once
// A simulated method as CSV, as `trajlab-cli simulate --out` writes it: its metadata as "# key:
// value" lines (io/export_meta.h: content "simulation"), then the plan's columns
// (t,q1,q2,dq1,dq2,ddq1,ddq2,x,y) and the actual motion's q1_act,q2_act,dq1_act,dq2_act,tau1,
// tau2,x_act,y_act; one row per servo sample; SI; full double precision.

#include <string>

#include "pipeline/plan_result.h"
#include "sim/servo_simulation.h"

namespace trajlab {

constexpr const char* kSimulationCsvHeader =
    "t,q1,q2,dq1,dq2,ddq1,ddq2,x,y,q1_act,q2_act,dq1_act,dq2_act,tau1,tau2,x_act,y_act\n";

// The file's text. Throws Error "lspb: tau1 = nan at t = 0.5 s is not finite; TrajLab writes
// finite numbers only" for a NaN or an infinity anywhere.
std::string simulationCsv(const PlanResult& plan, const SimulationResult& sim);

struct ExportMeta;

// Writes `meta`'s lines and simulationCsv atomically. Throws Error "FILE: the simulation is written
// as CSV (.csv), not '.json'" for another extension, or a write error naming the file.
void saveSimulation(const std::string& file, const ExportMeta& meta, const PlanResult& plan,
                    const SimulationResult& sim);

}  // namespace trajlab
