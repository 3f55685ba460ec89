#pragma once
// The simulated SCARA driven by a controller's pulses: the servo's set-point in each timer period
// is the encoder count the pulses have reached (host/commanded_motion.h), and the measured
// position is read in the same whole pulses — what the streamed commands actually do to the arm.

#include "host/tick_stream.h"
#include "pipeline/plan_result.h"
#include "sim/servo_simulation.h"

namespace trajlab {

struct PreparedScenario;

// `scenario` as the controller runs it: sampled at `ticks`' period, the servo's encoder at their
// resolution (the first axis's: the simulation has one), on the knots a deviation spec finds at
// the scenario's own servo period. Throws Error as prepare() does.
PreparedScenario prepareForTicks(const Scenario& scenario, const TickStream& ticks);

// Runs the arm of `prepared` (from prepareForTicks) on `ticks`, on `sim` (built from the same
// scenario). Throws Error as simulateServo does.
SimulationResult simulateTicks(SimModel& sim, const PreparedScenario& prepared,
                               const TickStream& ticks);

}  // namespace trajlab
