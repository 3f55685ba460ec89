// Table 2 metrics on tiny cases computed by hand: an arc around the robot's base, where θ2 is
// constant and θ1 moves with the path angle.

#include <gtest/gtest.h>

#include <cmath>

#include "metrics/compute_metrics.h"
#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method.h"

namespace trajlab {
namespace {

// A quarter circle of radius 0.5 m around the base, one segment lasting 1 s.
Scenario quarterCircle(Method method, int segments) {
  Scenario s;
  s.path.type = PathSpec::Type::Arc;
  s.path.center = Vec2::Zero();
  s.path.radius = 0.5;
  s.path.startDeg = 0;
  s.path.endDeg = 90;
  s.knots = {KnotSpec::Mode::Segments, segments, 1.0};
  s.timing = {TimingSpec::Mode::Duration, 0, 1.0, 0};
  s.planner.method = method;
  return s;
}

TEST(Metrics, LinearOnAnArcAroundTheBaseTracksExactlyAndHasTwoImpulses) {
  const PreparedScenario prepared = prepare(quarterCircle(Method::Linear, 4));
  const PlanResult r = planMethod(prepared);
  const Metrics& m = r.metrics;
  const double omega = kPi / 2;  // θ1 sweeps 90° in 1 s at a constant rate
  EXPECT_NEAR(m.duration, 1.0, 1e-15);
  EXPECT_LT(m.cartesianError.max, 1e-12);
  EXPECT_LT(m.geometricCartesianError.max, 1e-12);
  for (const JointMetrics& jm : m.joints) EXPECT_LT(jm.pathError.max, 1e-12);
  const JointMetrics& j1 = m.joints[0];
  EXPECT_NEAR(j1.maxVel, omega, 1e-12);
  EXPECT_NEAR(j1.meanVel, omega, 1e-12);
  EXPECT_EQ(j1.maxAcc, 0.0);
  ASSERT_EQ(j1.impulses.size(), 2u);  // start and stop only: the velocity is the same at every knot
  EXPECT_EQ(j1.impulses[0].t, 0.0);
  EXPECT_NEAR(j1.impulses[0].dv, omega, 1e-12);
  EXPECT_NEAR(j1.impulses[1].dv, -omega, 1e-12);
  EXPECT_NEAR(j1.meanAccInclImpulses, 2 * omega / 1.0, 1e-12);
  EXPECT_TRUE(m.joints[1].impulses.empty());  // θ2 does not move
  EXPECT_NEAR(m.joints[1].maxVel, 0.0, 1e-12);
  const std::vector<Continuity> expected{Continuity::C0, Continuity::C2, Continuity::C2,
                                         Continuity::C2, Continuity::C0};
  EXPECT_EQ(m.continuity, expected);
}

TEST(Metrics, CubicOnTheArcStaysOnThePathButLagsTheClock) {
  // One cubic from rest to rest: θ1 = θ1_0 + Δ(3u² − 2u³) against the desired θ1_0 + Δu.
  const PreparedScenario prepared = prepare(quarterCircle(Method::Cubic, 1));
  const Metrics m = planMethod(prepared).metrics;
  const double delta = kPi / 2;
  // Geometric: on the circle all the time (θ2 constant).
  EXPECT_LT(m.geometricCartesianError.max, 1e-12);
  EXPECT_LT(m.joints[0].geometricPathError.max, 1e-12);
  // Time-synchronous: max |u − 3u² + 2u³| = 1/(6√3) at u = (1 − 1/√3)/2; its integral over [0, 1]
  // is 1/16, and the mean over the 1001 samples (zero at both ends) is 1000/1001 of it.
  EXPECT_NEAR(m.joints[0].pathError.max, delta / (6 * std::sqrt(3.0)), 1e-6);
  EXPECT_NEAR(m.joints[0].pathError.mean, delta / 16 * 1000 / 1001, 1e-6);
  EXPECT_NEAR(m.cartesianError.max, 2 * 0.5 * std::sin(delta / (12 * std::sqrt(3.0))), 1e-6);
  EXPECT_LT(m.joints[1].pathError.max, 1e-12);
  // Velocity peak 1.5Δ at u = 1/2, acceleration ±6Δ at the ends, jerk 12Δ.
  EXPECT_NEAR(m.joints[0].maxVel, 1.5 * delta, 1e-12);
  EXPECT_NEAR(m.joints[0].maxAcc, 6 * delta, 1e-12);
  EXPECT_NEAR(m.joints[0].maxJerk, 12 * delta, 1e-11);
  EXPECT_TRUE(m.joints[0].impulses.empty());
  // Mean |a| over the samples: Δ|6 − 12u| integrates to 3Δ; the 1001 samples add half of both
  // end values (6Δ each) to 1000 times the integral.
  EXPECT_NEAR(m.joints[0].meanAcc, (1000 * 3 * delta + 6 * delta) / 1001, 1e-6);
  EXPECT_EQ(m.continuity, (std::vector<Continuity>{Continuity::C1, Continuity::C1}));
}

TEST(Metrics, SamplesAreOnTheServoGridPlusTheEnd) {
  Scenario s = quarterCircle(Method::Linear, 1);
  s.servoPeriod = 0.003;  // 1 s is not a multiple of 3 ms
  const PlanResult r = planMethod(prepare(s));
  ASSERT_EQ(r.samples.size(), 335u);  // 0, 3 ms, …, 999 ms, then 1 s
  EXPECT_DOUBLE_EQ(r.samples[1].t, 0.003);
  EXPECT_DOUBLE_EQ(r.samples[333].t, 0.999);
  EXPECT_EQ(r.samples.back().t, 1.0);
}

}  // namespace
}  // namespace trajlab
