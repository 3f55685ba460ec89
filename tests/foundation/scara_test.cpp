// SCARA kinematics: FK∘IK identity, branches, unwrapping, workspace boundary, messages.

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>

#include "common/error.h"
#include "robot/scara.h"

namespace trajlab {
namespace {

ScaraParams paperArm(int elbow) {
  ScaraParams p;
  p.l1 = 0.294;
  p.l2 = 0.362;
  p.elbow = elbow;
  p.limits = {{{degToRad(-360), degToRad(360)}, {degToRad(-180), degToRad(180)}}};
  return p;
}

TEST(Scara, ForwardKinematicsOfKnownPoses) {
  const Scara robot(paperArm(1));
  EXPECT_NEAR(robot.forward({0, 0}).x(), 0.656, 1e-15);
  EXPECT_NEAR(robot.forward({0, 0}).y(), 0.0, 1e-15);
  const Vec2 p = robot.forward({kPi / 2, kPi / 2});  // upper arm along +y, forearm along −x
  EXPECT_NEAR(p.x(), -0.362, 1e-15);
  EXPECT_NEAR(p.y(), 0.294, 1e-15);
}

TEST(Scara, ForwardOfInverseIsIdentityOnRandomReachablePointsForBothBranches) {
  std::mt19937 rng(20261212);
  for (int elbow : {1, -1}) {
    const Scara robot(paperArm(elbow));
    std::uniform_real_distribution<double> radius(robot.innerRadius() + 1e-6,
                                                  robot.outerRadius() - 1e-6);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    for (int i = 0; i < 2000; ++i) {
      const double r = radius(rng), a = angle(rng);
      const Vec2 p(r * std::cos(a), r * std::sin(a));
      const Joints q = robot.inverse(p);
      EXPECT_NEAR((robot.forward(q) - p).norm(), 0.0, 1e-12) << "at " << p.transpose();
      if (elbow == 1) {
        EXPECT_GE(q[1], 0.0);
        EXPECT_LE(q[1], kPi);
      } else {
        EXPECT_LE(q[1], 0.0);
        EXPECT_GE(q[1], -kPi);
      }
    }
  }
}

TEST(Scara, UnwrapKeepsTheta1ContinuousAlongAPathCrossingPi) {
  const Scara robot(paperArm(1));
  // A circle of radius 0.5 around the base: θ1 crosses ±π half-way.
  std::vector<Vec2> points;
  for (int k = 0; k <= 360; ++k) {
    const double a = 2.0 * kPi * k / 360.0;  // one full turn
    points.emplace_back(0.5 * std::cos(a), 0.5 * std::sin(a));
  }
  const std::vector<Joints> q = robot.inverseAlong(points);
  for (size_t k = 1; k < q.size(); ++k)
    ASSERT_LT(std::abs(q[k][0] - q[k - 1][0]), degToRad(1.5)) << "jump at sample " << k;
  // After one turn θ1 has grown by exactly 2π (the ±360° limit allows it).
  EXPECT_NEAR(q.back()[0] - q.front()[0], 2 * kPi, 1e-9);
}

TEST(Scara, WorkspaceBoundaryIsReachableAndJustOutsideIsNot) {
  const Scara robot(paperArm(1));
  EXPECT_TRUE(robot.reachable({0.656, 0.0}));  // fully stretched
  EXPECT_TRUE(robot.reachable({0.068, 0.0}));  // fully folded
  EXPECT_FALSE(robot.reachable({0.656 + 1e-9, 0.0}));
  EXPECT_FALSE(robot.reachable({0.068 - 1e-9, 0.0}));
  const Joints stretched = robot.inverse({0.0, 0.656});
  EXPECT_NEAR(stretched[1], 0.0, 1e-7);
  EXPECT_NEAR(robot.manipulability(stretched), 0.0, 1e-7);
}

TEST(Scara, UnreachablePointNamesThePointAndTheRadii) {
  const Scara robot(paperArm(1));
  try {
    robot.inverse({0.7, 0.0});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "point (0.7, 0) m is at radius 0.7 m, outside the reachable annulus "
                 "0.068 m ≤ r ≤ 0.656 m");
  }
}

TEST(Scara, JointLimitThatFailsIsNamed) {
  ScaraParams p = paperArm(1);
  p.limits[1] = {degToRad(-150), degToRad(150)};
  const Scara robot(p);
  // Near the folded pose θ2 approaches 180°: beyond the ±150° limit.
  EXPECT_EQ(robot.unreachableReason({0.08, 0.0}),
            "point (0.08, 0) m needs θ2 = 172.593 deg, outside the joint 2 limit [-150, 150] deg");
  p = paperArm(1);
  p.limits[0] = {degToRad(-90), degToRad(90)};
  const Scara limited(p);
  EXPECT_EQ(limited.unreachableReason({-0.5, -0.1}),
            "point (-0.5, -0.1) m needs θ1 = 147.232 deg, outside the joint 1 limit [-90, 90] deg");
}

TEST(Scara, JacobianMatchesFiniteDifferences) {
  const Scara robot(paperArm(1));
  const Joints q(0.3, 1.1);
  const Eigen::Matrix2d j = robot.jacobian(q);
  const double h = 1e-7;
  for (int c = 0; c < 2; ++c) {
    Joints dq = Joints::Zero();
    dq[c] = h;
    const Vec2 d = (robot.forward(q + dq) - robot.forward(q - dq)) / (2 * h);
    EXPECT_NEAR(j(0, c), d.x(), 1e-8);
    EXPECT_NEAR(j(1, c), d.y(), 1e-8);
  }
  EXPECT_NEAR(std::abs(j.determinant()), robot.manipulability(q), 1e-15);
}

TEST(Scara, BadParametersAreRejected) {
  ScaraParams p = paperArm(1);
  p.l1 = -0.1;
  EXPECT_THROW({ Scara r(p); }, Error);
  p = paperArm(1);
  p.elbow = 0;
  try {
    Scara r(p);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "robot.elbow = 0 must be 1 or -1");
  }
}

}  // namespace
}  // namespace trajlab
