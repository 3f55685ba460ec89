// JointPath: θ1 follows the path continuously and within its limit, or the path is refused where
// it crosses.

#include "joint_path/joint_path.h"

#include <gtest/gtest.h>

#include <random>

#include "common/error.h"
#include "knots/knot_set.h"
#include "scenario/scenario.h"

namespace trajlab {
namespace {

Scara robotWithLimits(double lo1Deg, double hi1Deg) {
  ScaraParams p = paperExample().robot.params();
  p.limits[0] = {degToRad(lo1Deg), degToRad(hi1Deg)};
  return Scara(p);
}

// The 300° arc round the base of issue 8: θ1 went from 341.6° at P9 to 6.6° at P10.
Path arc300() {
  return Path::arc({0, 0}, 0.45, degToRad(170), degToRad(110), true);
}

TEST(JointPath, ThetaOneJumpedAWholeTurnAtItsLimit) {
  const KnotSet knots = buildKnots(arc300(), {KnotSpec::Mode::Segments, 12, 1},
                                   {TimingSpec::Mode::Speed, 0.2}, robotWithLimits(-360, 360));
  // Continuous: every segment sweeps the same 25° of θ1, within ±360°.
  for (int k = 0; k < 12; ++k)
    EXPECT_NEAR(radToDeg(knots.q[k + 1][0] - knots.q[k][0]), 25.0, 1e-9) << k;
  EXPECT_GE(radToDeg(knots.q.front()[0]), -360);
  EXPECT_LE(radToDeg(knots.q.back()[0]), 360);
  // The only turn that fits starts at 116.6° − 360°.
  EXPECT_NEAR(radToDeg(knots.q.front()[0]), -243.364686, 1e-6);
}

TEST(JointPath, ThetaOneBeyondItsLimitIsRefusedWhereItCrosses) {
  try {
    JointPath(arc300(), robotWithLimits(-200, 200));
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "path at s = 0.654745 m of 2.35619 m: θ1 leaves the joint 1 limit [-200, 200] deg "
                 "at point (-0.128826, -0.431166) m, crossing 200 deg; θ1 follows the path "
                 "continuously (from 116.635 deg at its start, sweeping 300 deg) and no whole "
                 "turn keeps it within the limit");
  }
}

TEST(JointPath, TheStartTurnClosestToZeroIsTakenWhenSeveralFit) {
  // A short arc fits on either turn of [−360°, 360°]: the one nearest 0 is taken.
  const JointPath joints(Path::arc({0, 0}, 0.45, degToRad(10), degToRad(40), true),
                         robotWithLimits(-360, 360));
  EXPECT_NEAR(joints.theta1Max() - joints.theta1Min(), degToRad(30), 1e-9);
  EXPECT_LT(std::abs(joints.at(0)[0]), kPi);
}

TEST(JointPath, AtEqualsInverseKinematicsOnTheChosenTurn) {
  // Seeded: random arc-length queries on the paper line equal Scara::inverse there.
  const Scenario paper = paperExample();
  const Scara robot(paper.robot.params());
  const Path path = paper.path.build();
  const JointPath joints(path, robot);
  std::mt19937 random(8);
  std::uniform_real_distribution<double> s(0, path.length());
  for (int i = 0; i < 1000; ++i) {
    const double at = s(random);
    const Joints expected = robot.inverse(path.pointAt(at));
    EXPECT_NEAR(joints.at(at)[0], expected[0], 1e-12);
    EXPECT_NEAR(joints.at(at)[1], expected[1], 1e-12);
  }
}

TEST(JointPath, ThetaTwoLimitCrossingIsNamed) {
  ScaraParams p = paperExample().robot.params();
  p.limits[1] = {degToRad(0), degToRad(120)};
  try {
    JointPath(Path::polyline({{0.6, 0.0}, {0.2, 0.0}}), Scara(p));
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "path at s = 0.266755 m of 0.4 m: leaves the joint 2 limit [0, 120] deg at point "
                 "(0.333245, 0) m");
  }
}

}  // namespace
}  // namespace trajlab
