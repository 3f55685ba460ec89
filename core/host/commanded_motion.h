#pragma once
// The motion a tick stream commands, as plan samples: at the end of each period the encoder count
// it has reached (start + the pulses so far), its rate over the next period and the change of
// that rate, on the scenario's reference times — so that what a controller executed can be
// measured (Table 2) and run on the simulated arm (sim/executed_simulation.h) like any plan.

#include <vector>

#include "host/tick_stream.h"
#include "pipeline/plan_result.h"

namespace trajlab {

struct PreparedScenario;

// The samples of `ticks` on `prepared` (planned at the ticks' period: its reference times are the
// period boundaries; periods beyond the reference, a safe stop's ramp, follow at the period and
// keep the last desired point). Sample k: q = count_k / ppr, dq = (count_{k+1} − count_k) /
// (t_{k+1} − t_k) / ppr (0 after the last period), ddq the change of dq per period.
std::vector<Sample> commandedSamples(const PreparedScenario& prepared, const TickStream& ticks);

// The same as a plan (no pieces; its metrics those of the samples), to simulate or measure.
PlanResult commandedPlan(const PreparedScenario& prepared, const TickStream& ticks);

}  // namespace trajlab
