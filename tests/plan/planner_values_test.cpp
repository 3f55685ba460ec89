// Hand values and the paper's formulas: textbook cubic and LSPB, eqs. 10, 11, 14, the 4-3…4 start
// and end blocks, the three-segment blocks, the block spline's special cases and the α rule.

#include <gtest/gtest.h>

#include <random>

#include "common/error.h"
#include "knot_sets.h"
#include "plan/method.h"
#include "plan/planner_settings.h"
#include "plan_checks.h"

namespace trajlab {
namespace {

PlannerSettings settingsFor(Method method) {
  PlannerSettings s;
  s.method = method;
  return s;
}

// Velocity of joint j at knot k (from the right; at the end from the left).
double knotVelocity(const Trajectory& tr, const std::vector<JointKnot<double>>& knots, int k,
                    int j) {
  return k + 1 < static_cast<int>(knots.size()) ? tr.at(knots[k].t).dq[j]
                                                : tr.leftLimit(knots[k].t).dq[j];
}

double slope(const std::vector<JointKnot<double>>& knots, int k, int j) {
  return (knots[k].q[j] - knots[k - 1].q[j]) / (knots[k].t - knots[k - 1].t);
}

// Craig, Introduction to Robotics: 15° → 75° in 3 s from rest to rest (degree units).
TEST(PlannerValues, CraigCubic) {
  const std::vector<JointKnot<double>> knots = {{0.0, {15, 15}}, {3.0, {75, 75}}};
  const auto pieces = planBatch(settingsFor(Method::Cubic), knots);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].degree, 3);
  EXPECT_DOUBLE_EQ(pieces[0].c[0][0], 15);
  EXPECT_DOUBLE_EQ(pieces[0].c[0][1], 0);
  EXPECT_DOUBLE_EQ(pieces[0].c[0][2], 20);
  EXPECT_NEAR(pieces[0].c[0][3], -4.44, 0.005);
  EXPECT_DOUBLE_EQ(pieces[0].c[0][3], -40.0 / 9);
}

// A single LSPB segment 0 → 60 in tf = 3 s from rest to rest, tb = tf/4 = 0.75 s:
// V = 60/2.25 = 26.667, blend acceleration V/tb = 35.556, 10 at tb, 50 at tf − tb.
TEST(PlannerValues, TextbookLspb) {
  const std::vector<JointKnot<double>> knots = {{1.0, {0, 0}}, {4.0, {60, -60}}};
  const auto pieces = planBatch(settingsFor(Method::Lspb), knots);
  ASSERT_EQ(pieces.size(), 3u);
  const double V = 60 / 2.25, a = V / 0.75;
  EXPECT_DOUBLE_EQ(pieces[0].t0, 1.0);
  EXPECT_DOUBLE_EQ(pieces[0].duration, 0.75);
  EXPECT_DOUBLE_EQ(pieces[0].c[0][2], a / 2);
  EXPECT_DOUBLE_EQ(pieces[1].t0, 1.75);
  EXPECT_DOUBLE_EQ(pieces[1].duration, 1.5);
  EXPECT_DOUBLE_EQ(pieces[1].c[0][0], 10);
  EXPECT_DOUBLE_EQ(pieces[1].c[0][1], V);
  EXPECT_DOUBLE_EQ(pieces[2].t0, 3.25);
  EXPECT_DOUBLE_EQ(pieces[2].c[0][0], 50);
  EXPECT_DOUBLE_EQ(pieces[2].c[0][1], V);
  EXPECT_DOUBLE_EQ(pieces[2].c[0][2], -a / 2);
  EXPECT_DOUBLE_EQ(pieces[2].c[1][2], a / 2);  // joint 2 mirrors joint 1
  EXPECT_FALSE(pieces[0].endsAtKnot);
  EXPECT_FALSE(pieces[1].endsAtKnot);
  EXPECT_TRUE(pieces[2].endsAtKnot);
  // BBPB: two parabolas of tf/2, V = 40, acceleration ±26.667, 30 at the middle.
  const auto bang = planBatch(settingsFor(Method::Bbpb), knots);
  ASSERT_EQ(bang.size(), 2u);
  EXPECT_DOUBLE_EQ(bang[0].duration, 1.5);
  EXPECT_DOUBLE_EQ(bang[0].c[0][2], 40 / 1.5 / 2);
  EXPECT_DOUBLE_EQ(bang[1].c[0][0], 30);
  EXPECT_DOUBLE_EQ(bang[1].c[0][1], 40);
}

// LSPB on many knots: eq. 11 knot velocities, blend times r·tf, blend accelerations (V − v)/tb.
TEST(PlannerValues, LspbBlendsAndKnotVelocities) {
  const auto knots = test::makeKnots(test::shapes()[1], 9, 2.97);
  PlannerSettings s = settingsFor(Method::Lspb);
  s.blendRatio = 0.3;
  const auto pieces = planBatch(s, knots);
  ASSERT_EQ(pieces.size(), 27u);
  const Trajectory tr(pieces);
  for (int i = 0; i < 9; ++i) {
    const Piece<double>&in = pieces[3 * i], &lin = pieces[3 * i + 1], &out = pieces[3 * i + 2];
    const double tf = knots[i + 1].t - knots[i].t;
    EXPECT_DOUBLE_EQ(in.duration, 0.3 * tf);
    EXPECT_EQ(lin.degree, 1);
    EXPECT_EQ(in.segment, i);
    EXPECT_EQ(in.block, i);
    for (int j = 0; j < kJoints; ++j) {
      const double v0 = i == 0 ? 0 : (slope(knots, i, j) + slope(knots, i + 1, j)) / 2;
      const double v1 = i == 8 ? 0 : (slope(knots, i + 1, j) + slope(knots, i + 2, j)) / 2;
      const double V = lin.c[j][1], tb = in.duration;
      EXPECT_NEAR(knotVelocity(tr, knots, i, j), v0, 1e-12);
      EXPECT_NEAR(2 * in.c[j][2], (V - v0) / tb, 1e-9);
      EXPECT_NEAR(2 * out.c[j][2], (v1 - V) / tb, 1e-9);
      const double delta = knots[i + 1].q[j] - knots[i].q[j];
      EXPECT_NEAR(V, (delta - tb * (v0 + v1) / 2) / (tf - tb), 1e-12);
    }
  }
}

// 3-3…3: block ends by eq. 11, interior knots by eq. 10 (with the corrected sign).
TEST(PlannerValues, CubicFollowsEquations10And11) {
  const auto knots = test::makeKnots(test::shapes()[1], 6, 3.0);
  const Trajectory tr(planBatch(settingsFor(Method::Cubic), knots));
  for (int j = 0; j < kJoints; ++j) {
    auto v = [&](int k) { return knotVelocity(tr, knots, k, j); };
    EXPECT_EQ(v(0), 0);
    EXPECT_NEAR(v(6), 0, 1e-12);
    for (int k : {2, 4})
      EXPECT_NEAR(v(k), (slope(knots, k, j) + slope(knots, k + 1, j)) / 2, 1e-12);
    for (int b : {1, 3, 5}) {
      const double ta = knots[b].t - knots[b - 1].t, tb = knots[b + 1].t - knots[b].t;
      const double qa = knots[b - 1].q[j], qb = knots[b].q[j], qc = knots[b + 1].q[j];
      const double eq10 =
          (3 * (tb / ta) * (qb - qa) + 3 * (ta / tb) * (qc - qb) - v(b - 1) * tb - v(b + 1) * ta) /
          (2 * (ta + tb));
      EXPECT_NEAR(v(b), eq10, 1e-12) << "knot " << b;
    }
  }
}

// 3-2(3)…3: every knot velocity by eq. 14 (time factors squared), from v_0 = 0.
TEST(PlannerValues, OverlappedFollowsEquation14) {
  const auto knots = test::makeKnots(test::shapes()[1], 7, 2.0);
  const Trajectory tr(planBatch(settingsFor(Method::Overlapped), knots));
  for (int j = 0; j < kJoints; ++j) {
    double va = 0;
    for (int b = 1; b < 7; ++b) {
      const double ta = knots[b].t - knots[b - 1].t, tb = knots[b + 1].t - knots[b].t;
      const double qa = knots[b - 1].q[j], qb = knots[b].q[j], qc = knots[b + 1].q[j];
      const double eq14 =
          ((ta / tb) * (qc - qb) + 3 * (tb / ta) * (qb - qa) - tb * va) / (ta + 2 * tb);
      EXPECT_NEAR(knotVelocity(tr, knots, b, j), eq14, 1e-12) << "knot " << b;
      va = knotVelocity(tr, knots, b, j);
    }
    EXPECT_NEAR(knotVelocity(tr, knots, 7, j), 0, 1e-12);
  }
}

// 4-3…4 on n = 4: v_1 from the start block, v_2 by eq. 11, v_3 from the end block (paper-notes).
TEST(PlannerValues, QuarticEndBlocks) {
  const auto knots = test::makeKnots(test::shapes()[1], 4, 2.0);
  const auto pieces = planBatch(settingsFor(Method::CubicQuarticEnds), knots);
  ASSERT_EQ(pieces.size(), 4u);
  EXPECT_EQ(pieces[0].degree, 4);
  EXPECT_EQ(pieces[1].degree, 3);
  EXPECT_EQ(pieces[2].degree, 3);
  EXPECT_EQ(pieces[3].degree, 4);
  const Trajectory tr(pieces);
  auto T = [&](int i) { return knots[i + 1].t - knots[i].t; };
  for (int j = 0; j < kJoints; ++j) {
    auto d = [&](int i) { return knots[i].q[j] - knots[i - 1].q[j]; };
    const double v2 = (slope(knots, 2, j) + slope(knots, 3, j)) / 2;
    EXPECT_NEAR(knotVelocity(tr, knots, 2, j), v2, 1e-12);
    const double v1 =
        (3 * (T(0) / T(1)) * d(2) + 6 * (T(1) / T(0)) * d(1) - T(0) * v2) / (2 * T(0) + 3 * T(1));
    EXPECT_NEAR(knotVelocity(tr, knots, 1, j), v1, 1e-12);
    const double ta = T(2), tb = T(3);
    const double v3 = (3 * (tb / ta) * d(3) + 6 * (ta / tb) * d(4) - tb * v2) / (3 * ta + 2 * tb);
    EXPECT_NEAR(knotVelocity(tr, knots, 3, j), v3, 1e-12);
  }
}

// 4-3…4 with odd n: the last block is the single quartic P_{n−1}P_n, v_{n−1} by eq. 11, a_n = 0.
TEST(PlannerValues, QuarticEndsOddRule) {
  const auto knots = test::makeKnots(test::shapes()[1], 5, 2.0);
  const auto pieces = planBatch(settingsFor(Method::CubicQuarticEnds), knots);
  ASSERT_EQ(pieces.size(), 5u);
  EXPECT_EQ(pieces[4].degree, 4);
  EXPECT_EQ(pieces[4].block, 2);
  EXPECT_EQ(pieces[3].block, 1);
  const Trajectory tr(pieces);
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_NEAR(knotVelocity(tr, knots, 4, j), (slope(knots, 4, j) + slope(knots, 5, j)) / 2,
                1e-12);
    EXPECT_NEAR(tr.leftLimit(knots[5].t).ddq[j], 0, 1e-9);
    EXPECT_NEAR(tr.leftLimit(knots[5].t).dq[j], 0, 1e-12);
  }
}

// Three-segment blocks: v and a continuous at the interior knots, block ends at eq. 11 with a = 0,
// the block layout by n mod 3.
TEST(PlannerValues, ThreeSegmentBlocks) {
  for (Method method : {Method::Block434, Method::Block353}) {
    const bool q434 = method == Method::Block434;
    SCOPED_TRACE(q434 ? "4-3-4" : "3-5-3");
    auto degrees = [&](int n) {
      std::vector<int> d;
      for (const auto& p : planBatch(settingsFor(method), test::makeKnots(test::shapes()[1], n, 2)))
        d.push_back(p.degree);
      return d;
    };
    EXPECT_EQ(degrees(3), q434 ? std::vector<int>({4, 3, 4}) : std::vector<int>({3, 5, 3}));
    EXPECT_EQ(degrees(8), q434 ? std::vector<int>({1, 4, 3, 4, 4, 3, 4, 1})
                               : std::vector<int>({1, 3, 5, 3, 3, 5, 3, 1}));
    EXPECT_EQ(degrees(7), q434 ? std::vector<int>({4, 3, 4, 4, 3, 4, 5})
                               : std::vector<int>({3, 5, 3, 3, 5, 3, 5}));
    const auto knots = test::makeKnots(test::shapes()[1], 6, 3.0);
    const Trajectory tr(planBatch(settingsFor(method), knots));
    for (int k = 1; k < 6; ++k) {
      const JointState l = tr.leftLimit(knots[k].t), r = tr.at(knots[k].t);
      EXPECT_NEAR((l.dq - r.dq).norm(), 0, 1e-10) << "knot " << k;
      EXPECT_NEAR((l.ddq - r.ddq).norm(), 0, 1e-8) << "knot " << k;
    }
    for (int j = 0; j < kJoints; ++j) {
      EXPECT_NEAR(knotVelocity(tr, knots, 3, j), (slope(knots, 3, j) + slope(knots, 4, j)) / 2,
                  1e-12);
      EXPECT_NEAR(tr.at(knots[3].t).ddq[j], 0, 1e-9);
      EXPECT_NEAR(tr.leftLimit(knots[3].t).ddq[j], 0, 1e-8);
    }
    // n = 8: linear ends, the blocks start and end with their slopes at zero acceleration.
    const auto k8 = test::makeKnots(test::shapes()[1], 8, 2.97);
    const Trajectory t8(planBatch(settingsFor(method), k8));
    for (int j = 0; j < kJoints; ++j) {
      EXPECT_NEAR(t8.at(k8[1].t).dq[j], slope(k8, 1, j), 1e-12);
      EXPECT_NEAR(t8.at(k8[1].t).ddq[j], 0, 1e-9);
      EXPECT_NEAR(t8.leftLimit(k8[7].t).dq[j], slope(k8, 8, j), 1e-12);
      EXPECT_NEAR(t8.leftLimit(k8[7].t).ddq[j], 0, 1e-8);
    }
  }
}

// Spline block: m = 2 is 3-3…3 and m = n the global spline, bit for bit (one code path).
TEST(PlannerValues, SplineBlockSpecialCases) {
  for (int n : {1, 2, 5, 8, 13}) {
    const auto knots = test::makeKnots(test::shapes()[1], n, 2.0);
    PlannerSettings s = settingsFor(Method::SplineBlock);
    s.blockSize = 2;
    test::expectIdentical(planBatch(s, knots), planBatch(settingsFor(Method::Cubic), knots));
    s.blockSize = n;
    test::expectIdentical(planBatch(s, knots), planBatch(settingsFor(Method::GlobalSpline), knots));
  }
}

// Linear + 3-3…3: v_1 = m_1, v_{n−1} = m_n, blocks from P_1 (block end P_3 by eq. 11).
TEST(PlannerValues, LinearCubicEnds) {
  const auto knots = test::makeKnots(test::shapes()[1], 8, 2.97);
  const auto pieces = planBatch(settingsFor(Method::LinearCubic), knots);
  ASSERT_EQ(pieces.size(), 8u);
  EXPECT_EQ(pieces.front().degree, 1);
  EXPECT_EQ(pieces.back().degree, 1);
  const Trajectory tr(pieces);
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_NEAR(knotVelocity(tr, knots, 1, j), slope(knots, 1, j), 1e-12);
    EXPECT_NEAR(tr.leftLimit(knots[7].t).dq[j], slope(knots, 8, j), 1e-12);
    EXPECT_NEAR(knotVelocity(tr, knots, 3, j), (slope(knots, 3, j) + slope(knots, 4, j)) / 2,
                1e-12);
  }
}

// The α rule on a hand case: t = 0, 1, 2; q1 = 0, 1, 2; q2 = 0, 0.5, 1. v_1 = (1, 0.5) by eq. 11.
// First segment: joint 1 leads, 4·tb(1 − tb) = 1 − tb/2, tb = (4.5 − √4.25)/8; the least α a
// blend of at most 0.5 s allows is A_1(0.5) = 0.75/0.25 = 3.
TEST(PlannerValues, AlphaBlendTime) {
  const std::vector<JointKnot<double>> knots = {{0, {0, 0}}, {1, {1, 0.5}}, {2, {2, 1}}};
  PlannerSettings s = settingsFor(Method::LspbCubic);
  s.alpha = 4;
  const auto pieces = planBatch(s, knots);
  ASSERT_EQ(pieces.size(), 6u);
  const double tb = (4.5 - std::sqrt(4.25)) / 8;
  EXPECT_NEAR(pieces[0].duration, tb, 1e-15);
  EXPECT_NEAR(2 * pieces[0].c[0][2], 4, 1e-12);  // joint 1 at α
  EXPECT_NEAR(2 * pieces[0].c[1][2], 2, 1e-12);  // joint 2 at half of it
  EXPECT_NEAR(pieces[5].duration, tb, 1e-15);    // the stop mirrors the start
  EXPECT_NEAR(2 * pieces[5].c[0][2], -4, 1e-12);
  s.alpha = 2;
  std::string message;
  try {
    planBatch(s, knots);
  } catch (const Error& e) {
    message = e.what();
  }
  EXPECT_EQ(message,
            "planner.alpha = 2 is too small for the first segment: blends of at most tf/2 = 0.5 s "
            "need at least 3 [rad/s^2]");
  s.alpha = 3;  // exactly the least value: tb = tf/2
  EXPECT_NEAR(planBatch(s, knots)[0].duration, 0.5, 1e-7);
}

// The α rule on random paths: the larger joint blend acceleration equals α at the chosen tb, and
// exceeds it at any shorter blend; both ends, both mixed methods, shared break times.
TEST(PlannerValues, AlphaRuleRandomised) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> dt(0.1, 0.5), dq(-0.5, 0.5), alpha(50, 2000);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<JointKnot<double>> knots = {{0, {0, 0}}};
    const int n = 2 + trial % 9;
    for (int k = 1; k <= n; ++k)
      knots.push_back(
          {knots.back().t + dt(rng), {knots.back().q[0] + dq(rng), knots.back().q[1] + dq(rng)}});
    PlannerSettings s = settingsFor(trial % 2 ? Method::LspbCubic : Method::LspbOverlapped);
    s.alpha = alpha(rng);
    std::vector<Piece<double>> pieces;
    try {
      pieces = planBatch(s, knots);
    } catch (const Error&) {
      continue;  // α too small for this path: the message is checked above
    }
    const Trajectory tr(pieces);
    for (bool start : {true, false}) {
      const Piece<double>& blend = start ? pieces.front() : pieces.back();
      const int seg = start ? 0 : n - 1;
      const double tf = knots[seg + 1].t - knots[seg].t;
      // The velocity at the segment's inner knot, and |A_j| of the formula at any tb.
      std::array<double, kJoints> w{}, d{};
      for (int j = 0; j < kJoints; ++j) {
        w[j] = knotVelocity(tr, knots, start ? 1 : n - 1, j) / 2;
        d[j] = knots[seg + 1].q[j] - knots[seg].q[j];
      }
      auto peak = [&](double tb) {
        double p = 0;
        for (int j = 0; j < kJoints; ++j)
          p = std::max(p, std::abs(d[j] - tb * w[j]) / (tb * (tf - tb)));
        return p;
      };
      const double tb = blend.duration;
      EXPECT_LE(tb, tf / 2 + 1e-15);
      double largest = 0;
      for (int j = 0; j < kJoints; ++j) largest = std::max(largest, std::abs(2 * blend.c[j][2]));
      EXPECT_NEAR(largest, *s.alpha, 1e-9 * *s.alpha) << "trial " << trial;
      EXPECT_NEAR(peak(tb), *s.alpha, 1e-9 * *s.alpha);
      for (double f : {0.999, 0.9, 0.5, 0.1}) EXPECT_GT(peak(f * tb), *s.alpha);
    }
  }
}

}  // namespace
}  // namespace trajlab
