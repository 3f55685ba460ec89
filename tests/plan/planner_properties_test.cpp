// Properties every method must have on many knot sets: knots hit, end conditions, the continuity
// classes the paper states, on-line = batch bit for bit, bounded memory.

#include <gtest/gtest.h>

#include <random>

#include "knot_sets.h"
#include "plan/method.h"
#include "plan/method_info.h"
#include "plan/planner_settings.h"
#include "plan_checks.h"

namespace trajlab {
namespace {

using test::expectIdentical;
using test::expectWellFormed;

// Smoothness the method promises at interior knot k of n: 0 velocity jumps, 1 C1 with an
// acceleration jump, 2 C2.
int expectedClass(Method method, int n, int k) {
  switch (method) {
    case Method::Linear:
      return 0;
    case Method::Lspb:
    case Method::Bbpb:
    case Method::Overlapped:
    case Method::LspbOverlapped:
    case Method::LinearOverlapped:
      return 1;
    case Method::Cubic:
    case Method::CubicQuarticEnds:
      return k % 2 == 0 ? 1 : 2;
    case Method::SplineBlock:
      return k % 3 == 0 ? 1 : 2;  // the tests use m = 3
    case Method::GlobalSpline:
    case Method::Block434:
    case Method::Block353:
      return 2;
    case Method::OverlappedQuarticEnds:
      return n <= 3 || k == 1 || k == n - 1 ? 2 : 1;
    case Method::LspbCubic:
    case Method::LinearCubic:
      return k == 1 || k == n - 1 || (k - 1) % 2 == 0 ? 1 : 2;
  }
  return 0;
}

// Whether the path starts and ends at constant velocity m_1 / m_n (a velocity jump from rest).
bool linearEnds(Method method, int n) {
  return method == Method::Linear || method == Method::LinearCubic ||
         method == Method::LinearOverlapped ||
         ((method == Method::Block434 || method == Method::Block353) && n % 3 == 2);
}

// Whether the path starts and ends at zero acceleration.
bool restAccelerationEnds(Method method) {
  return method == Method::CubicQuarticEnds || method == Method::OverlappedQuarticEnds ||
         method == Method::Block434 || method == Method::Block353 || method == Method::Linear;
}

PlannerSettings settingsFor(Method method) {
  PlannerSettings s;
  s.method = method;
  s.blockSize = 3;
  return s;
}

// All properties of one method on one knot set; `strict` also demands the jumps (curved data).
void checkMethod(Method method, const std::vector<JointKnot<double>>& knots, bool strict) {
  const int n = static_cast<int>(knots.size()) - 1;
  const PlannerSettings settings = settingsFor(method);
  const std::vector<Piece<double>> pieces = planBatch(settings, knots);
  expectIdentical(pieces, test::planOnline(settings, knots));
  const Trajectory tr(pieces);
  expectWellFormed(tr, knots);
  for (const auto& p : pieces) EXPECT_LE(p.degree, kMaxDegree);

  // Path ends: from and to rest, or at the first/last slope; zero acceleration where promised.
  const double vScale = test::scaleOf(tr, knots, &JointState::dq);
  const double aScale = test::scaleOf(tr, knots, &JointState::ddq);
  const JointState first = tr.at(knots.front().t), last = tr.leftLimit(knots.back().t);
  for (int j = 0; j < kJoints; ++j) {
    const double m1 = (knots[1].q[j] - knots[0].q[j]) / (knots[1].t - knots[0].t);
    const double mn = (knots[n].q[j] - knots[n - 1].q[j]) / (knots[n].t - knots[n - 1].t);
    const bool lin = linearEnds(method, n);
    EXPECT_NEAR(first.dq[j], lin ? m1 : 0, 1e-10 * vScale) << "start velocity";
    EXPECT_NEAR(last.dq[j], lin ? mn : 0, 1e-10 * vScale) << "end velocity";
    if (restAccelerationEnds(method)) {
      EXPECT_NEAR(first.ddq[j], 0, 1e-9 * aScale) << "start acceleration";
      EXPECT_NEAR(last.ddq[j], 0, 1e-9 * aScale) << "end acceleration";
    }
  }

  // Interior knots: the continuity class, and (strict) the jumps it allows really happen.
  for (int k = 1; k < n; ++k) {
    SCOPED_TRACE("knot " + std::to_string(k));
    const JointState l = tr.leftLimit(knots[k].t), r = tr.at(knots[k].t);
    const double dv = (l.dq - r.dq).cwiseAbs().maxCoeff();
    const double da = (l.ddq - r.ddq).cwiseAbs().maxCoeff();
    const int expected = expectedClass(method, n, k);
    if (expected >= 1) {
      EXPECT_LE(dv, 1e-9 * vScale);
    }
    if (expected >= 2) {
      EXPECT_LE(da, 1e-8 * aScale);
    }
    if (strict && expected == 0) {
      EXPECT_GT(dv, 1e-6 * vScale);
    }
    if (strict && expected == 1) {
      EXPECT_GT(da, 1e-6 * aScale);
    }
  }
}

TEST(PlannerProperties, EveryMethodOnEveryKnotSet) {
  for (const MethodInfo& info : allMethods()) {
    for (const test::Shape& shape : test::shapes()) {
      for (double s : {1.0, 2.0, 3.0}) {
        for (int n = info.minSegments; n <= 40; ++n) {
          SCOPED_TRACE(std::string(info.id) + " on " + shape.name + ", s = " + std::to_string(s) +
                       ", n = " + std::to_string(n));
          checkMethod(info.method, test::makeKnots(shape, n, s), shape.name == "curved");
          if (testing::Test::HasFailure()) return;
        }
      }
    }
  }
}

// Seeded random knots: uneven times, wandering joints.
TEST(PlannerProperties, RandomKnotSets) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> dt(0.05, 0.6), dq(-0.4, 0.4);
  for (int trial = 0; trial < 40; ++trial) {
    for (const MethodInfo& info : allMethods()) {
      const int n = info.minSegments + trial % 25;
      std::vector<JointKnot<double>> knots = {{-1.0, {0.1, -0.2}}};
      for (int k = 1; k <= n; ++k) {
        const auto& p = knots.back();
        knots.push_back({p.t + dt(rng), {p.q[0] + dq(rng), p.q[1] + dq(rng)}});
      }
      SCOPED_TRACE(std::string(info.id) + ", trial " + std::to_string(trial));
      checkMethod(info.method, knots, false);
      if (testing::Test::HasFailure()) return;
    }
  }
}

// Memory stays bounded on a long path and pieces come out as promptly as lookahead() says.
TEST(PlannerProperties, BoundedWindowOnTenThousandKnots) {
  const auto knots = test::makeKnots(test::shapes()[1], 10000, 2.0, 0.0, 2000.0);
  for (const MethodInfo& info : allMethods()) {
    if (info.blockSize == kWholePath) continue;  // holds the path by definition
    SCOPED_TRACE(std::string(info.id));
    const PlannerSettings settings = settingsFor(info.method);
    // The three-segment blocks plan on-line once they know n (their first segment depends on it).
    const bool needsN =
        info.family == PlannerFamily::Block434 || info.family == PlannerFamily::Block353;
    OnlinePlanner<double> planner(settings, needsN ? std::optional<int>(10000) : std::nullopt);
    const int bound = planner.blockSize() + planner.lookahead() + 2;
    int held = 0, coveredKnot = 0;
    for (int k = 0; k <= 10000; ++k) {
      planner.push(knots[k]);
      while (planner.hasPiece()) {
        const Piece<double> p = planner.popPiece();
        if (p.endsAtKnot) coveredKnot = p.segment + 1;
      }
      held = std::max(held, planner.heldKnots());
      EXPECT_GE(coveredKnot, k - planner.blockSize() - planner.lookahead()) << "knot " << k;
      if (testing::Test::HasFailure()) return;
    }
    planner.finish();
    EXPECT_LE(held, bound);
  }
}

TEST(PlannerProperties, GlobalSplineHoldsThePath) {
  PlannerSettings s = settingsFor(Method::GlobalSpline);
  OnlinePlanner<double> planner(s);
  const auto knots = test::makeKnots(test::shapes()[0], 50, 1.0);
  for (const auto& k : knots) planner.push(k);
  EXPECT_FALSE(planner.hasPiece());
  EXPECT_EQ(planner.heldKnots(), 51);
  planner.finish();
  EXPECT_TRUE(planner.hasPiece());
  EXPECT_EQ(planner.heldKnots(), 1);
}

}  // namespace
}  // namespace trajlab
