// The servo simulation: tracking with exact feed-forward, saturation, faster means worse, energy
// of a free swing, and the tracked Table 2 beside the planned one.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method.h"
#include "sim/servo_simulation.h"
#include "support/error_of.h"

namespace trajlab {
namespace {

// The paper's example at `speed` [m/s], planned with `method`, simulated.
struct SimRun {
  PreparedScenario prepared;
  PlanResult plan;
  SimulationResult sim;
};

SimRun simulated(Scenario s, Method method = Method::Lspb) {
  PreparedScenario prepared = prepare(s);
  PlanResult plan = planMethod(prepared, method);
  SimModel model(s);
  SimulationResult sim = simulateServo(model, prepared, plan);
  return {std::move(prepared), std::move(plan), std::move(sim)};
}

Scenario atSpeed(double speed) {
  Scenario s = paperExample();
  s.timing.speed = speed;
  return s;
}

TEST(SimServo, ACancelledTokenStopsOneSimulationItRanToItsEnd) {
  // The window cancels a simulation overtaken by an edit: inside the method, not only between.
  const Scenario s = paperExample();
  const PreparedScenario prepared = prepare(s);
  const PlanResult plan = planMethod(prepared, Method::Cubic);
  SimModel model(s);
  CancelToken token;
  token.cancel();
  EXPECT_THROW(simulateServo(model, prepared, plan, &token), Cancelled);
  EXPECT_EQ(simulateServo(model, prepared, plan).samples.size(), plan.samples.size());
}

TEST(SimServo, StiffServoWithExactFeedForwardTracksASlowTrajectory) {
  Scenario s = atSpeed(0.05);
  s.robot.dynamics.damping = {0, 0};
  s.robot.dynamics.friction = {0, 0};
  s.servo.kp = {2e4, 1e4};
  s.servo.kd = {300, 150};
  s.servo.accelerationFeedForward = true;
  const SimRun run = simulated(s);
  EXPECT_EQ(run.sim.samples.size(), run.plan.samples.size());
  EXPECT_LT(run.sim.tracking.maxError.maxCoeff(), degToRad(0.005));
  EXPECT_FALSE(run.sim.tracking.saturated);
  // The tracked path error is the planned one, within the tracking error.
  EXPECT_NEAR(run.sim.tracked.cartesianError.max, run.plan.metrics.cartesianError.max, 2e-5);
}

TEST(SimServo, StepsAndTimestepFollowTheServoPeriod) {
  Scenario s = paperExample();
  s.servo.timestep = 0.0003;  // 0.001 / 0.0003 = 3.3 → 3 steps a period
  EXPECT_DOUBLE_EQ(simulationTimestep(s), 0.001 / 3);
  const SimRun run = simulated(s);
  EXPECT_EQ(run.sim.steps, std::llround(run.plan.metrics.duration / (0.001 / 3)));
  EXPECT_EQ(run.sim.samples.front().q, run.plan.samples.front().q);
}

TEST(SimServo, TorqueSaturationIsReported) {
  Scenario s = paperExample();
  s.robot.dynamics.torqueLimit = {2, 1};
  const SimRun run = simulated(s);
  EXPECT_TRUE(run.sim.tracking.saturated);
  EXPECT_DOUBLE_EQ(run.sim.tracking.maxTorque[0], 2);
  bool any = false;
  for (const TrackedSample& t : run.sim.samples) {
    EXPECT_LE(std::abs(t.torque[0]), 2);
    EXPECT_LE(std::abs(t.torque[1]), 1);
    any = any || t.saturated[0];
  }
  EXPECT_TRUE(any);
  const SimRun unlimited = simulated(paperExample());
  EXPECT_FALSE(unlimited.sim.tracking.saturated);
  EXPECT_GT(unlimited.sim.tracking.maxTorque[0], 2);
}

TEST(SimServo, FasterTrajectoryTracksWorse) {
  const SimRun slow = simulated(atSpeed(0.1));
  const SimRun fast = simulated(atSpeed(0.4));
  for (int j = 0; j < 2; ++j) {
    EXPECT_GT(fast.sim.tracking.maxError[j], 2 * slow.sim.tracking.maxError[j]) << j;
    EXPECT_GT(fast.sim.tracking.rmsError[j], 1.5 * slow.sim.tracking.rmsError[j]) << j;
  }
}

TEST(SimServo, TrackedMetricsDescribeTheActualMotion) {
  const SimRun run = simulated(paperExample());
  const Metrics& t = run.sim.tracked;
  EXPECT_DOUBLE_EQ(t.duration, run.plan.metrics.duration);
  EXPECT_EQ(t.continuity.size(), run.plan.metrics.continuity.size());
  EXPECT_TRUE(t.joints[0].impulses.empty());
  // The default servo lags: the actual path error is larger than the planned one, the velocities
  // close to the planned ones.
  EXPECT_GT(t.cartesianError.max, run.plan.metrics.cartesianError.max);
  for (int j = 0; j < 2; ++j)
    EXPECT_NEAR(t.joints[j].maxVel, run.plan.metrics.joints[j].maxVel,
                0.1 * run.plan.metrics.joints[j].maxVel);
}

TEST(SimServo, FreeSwingConservesEnergy) {
  Scenario s = paperExample();
  s.robot.dynamics.damping = {0, 0};
  s.robot.dynamics.friction = {0, 0};
  SimModel sim(s);
  mjModel* m = sim.model();
  mjData* d = sim.data();
  m->opt.enableflags |= mjENBL_ENERGY;
  for (const int integrator : {mjINT_EULER, mjINT_RK4}) {
    m->opt.integrator = integrator;
    mj_resetData(m, d);
    d->qpos[sim.qposAddress(1)] = 1.0;
    d->qvel[sim.dofAddress(0)] = 2.0;
    d->qvel[sim.dofAddress(1)] = -3.0;
    mj_forward(m, d);
    const double e0 = d->energy[0] + d->energy[1];
    double worst = 0;
    for (int i = 0; i < 4000; ++i) {  // 2 s, no actuation
      mj_step(m, d);
      worst = std::max(worst, std::abs(d->energy[0] + d->energy[1] - e0) / e0);
    }
    EXPECT_LT(worst, integrator == mjINT_RK4 ? 1e-9 : 1e-3) << integrator;
  }
}

// Refused by prepare(), the stored pipeline's checks, so that validate and plan refuse it too.
TEST(SimServo, AnOverlongSimulationIsRefused) {
  Scenario s = atSpeed(0.0001);  // 5740 s
  s.servoPeriod = 0.01;
  s.servo.timestep = 1e-5;
  EXPECT_EQ(errorOf([&] { prepare(s); }),
            "simulating 5740 s at a 1e-05 s timestep takes 574000000 MuJoCo steps; TrajLab "
            "simulates at most 20000000 (raise servo.timestep)");
}

}  // namespace
}  // namespace trajlab
