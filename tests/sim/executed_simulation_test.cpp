// The arm driven by a controller's pulses: the commanded samples are the plan within half a pulse,
// and the simulated arm follows them as it follows the plan itself.

#include <gtest/gtest.h>

#include "common/resource_dir.h"
#include "host/commanded_motion.h"
#include "host/tick_stream.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method.h"
#include "scenario/scenario_file.h"
#include "sim/executed_simulation.h"

namespace trajlab {
namespace {

const std::string kPaper = paperExampleFile();
constexpr double kPpr = 31830.988618379067;

TEST(ExecutedSimulation, TheCommandedSamplesAreThePlanWithinHalfAPulse) {
  const Scenario paper = loadScenario(kPaper);
  const TickStream ticks = planTicks(paper, std::nullopt, 1000, {kPpr, kPpr});
  const PreparedScenario prepared = prepareForTicks(paper, ticks);
  const PlanResult plan = planMethod(prepared);
  const std::vector<Sample> commanded = commandedSamples(prepared, ticks);
  ASSERT_EQ(commanded.size(), plan.samples.size());
  for (std::size_t k = 0; k < commanded.size(); ++k) {
    EXPECT_DOUBLE_EQ(commanded[k].t, plan.samples[k].t);
    for (int j = 0; j < 2; ++j)
      EXPECT_LE(std::fabs(commanded[k].q[j] - plan.samples[k].q[j]), 0.5 / kPpr + 1e-12) << k;
  }
}

TEST(ExecutedSimulation, TheArmFollowsThePulsesAsItFollowsThePlan) {
  const Scenario paper = loadScenario(kPaper);
  const TickStream ticks = planTicks(paper, Method::LspbCubic, 1000, {kPpr, kPpr});
  const PreparedScenario prepared = prepareForTicks(paper, ticks);
  SimModel model(paper);
  const SimulationResult onPulses = simulateTicks(model, prepared, ticks);
  const SimulationResult onPlan =
      simulateServo(model, prepared, planMethod(prepared, Method::LspbCubic));
  ASSERT_EQ(onPulses.samples.size(), onPlan.samples.size());
  for (int j = 0; j < 2; ++j) {
    EXPECT_GT(onPulses.tracking.maxError[j], 0);
    // The set-points differ by at most half a pulse, the velocity feed-forward is the rate over
    // the next period (the plan's half a period later): the tracking errors agree within 10 %.
    EXPECT_NEAR(onPulses.tracking.maxError[j], onPlan.tracking.maxError[j],
                0.1 * onPlan.tracking.maxError[j]);
  }
  EXPECT_NEAR(onPulses.samples.back().q[0], onPlan.samples.back().q[0], 5 / kPpr);
}

}  // namespace
}  // namespace trajlab
