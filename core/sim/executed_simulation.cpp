#include "sim/executed_simulation.h"

#include "host/commanded_motion.h"
#include "pipeline/knots_for_accuracy.h"
#include "pipeline/prepared_scenario.h"

namespace trajlab {

PreparedScenario prepareForTicks(const Scenario& scenario, const TickStream& ticks) {
  // The knots the scenario's own servo period chose, sampled on the controller's grid.
  Scenario onTicks = resolveKnots(scenario).scenario;
  onTicks.servoPeriod = ticks.timerPeriodUs * 1e-6;
  onTicks.servo.pulsesPerRad = ticks.pulsesPerRad[0];
  return prepare(onTicks);
}

SimulationResult simulateTicks(SimModel& sim, const PreparedScenario& prepared,
                               const TickStream& ticks) {
  return simulateServo(sim, prepared, commandedPlan(prepared, ticks));
}

}  // namespace trajlab
