// The on-line planner as an object: push/pop orders, the given segment count, and the same code
// on a number type other than double (an operation-counting wrapper, as a later issue will use).

#include <gtest/gtest.h>

#include <cmath>

#include "knot_sets.h"
#include "plan/method.h"
#include "plan/method_info.h"
#include "plan/planner_settings.h"
#include "plan_checks.h"

namespace trajlab {
namespace {

// A double that counts its arithmetic: only what OnlinePlanner<T> may use.
struct Counted {
  double x = 0;
  static inline long ops = 0;
  Counted() = default;
  Counted(double v) : x(v) {}  // NOLINT: implicit from constants, as T(2) and double settings
  explicit operator double() const { return x; }
  friend Counted operator+(Counted a, Counted b) { return ++ops, Counted(a.x + b.x); }
  friend Counted operator-(Counted a, Counted b) { return ++ops, Counted(a.x - b.x); }
  friend Counted operator*(Counted a, Counted b) { return ++ops, Counted(a.x * b.x); }
  friend Counted operator/(Counted a, Counted b) { return ++ops, Counted(a.x / b.x); }
  friend Counted operator-(Counted a) { return ++ops, Counted(-a.x); }
  friend bool operator<(Counted a, Counted b) { return a.x < b.x; }
  friend bool operator<=(Counted a, Counted b) { return a.x <= b.x; }
  friend bool operator==(Counted a, Counted b) { return a.x == b.x; }
  friend Counted sqrt(Counted a) { return ++ops, Counted(std::sqrt(a.x)); }
};

TEST(OnlinePlanner, PopOrderDoesNotMatter) {
  const auto knots = test::makeKnots(test::shapes()[1], 23, 2.0);
  for (const MethodInfo& info : allMethods()) {
    SCOPED_TRACE(std::string(info.id));
    PlannerSettings s;
    s.method = info.method;
    OnlinePlanner<double> planner(s);
    for (const auto& k : knots) planner.push(k);
    planner.finish();
    std::vector<Piece<double>> late;
    while (planner.hasPiece()) late.push_back(planner.popPiece());
    test::expectIdentical(late, test::planOnline(s, knots));
    test::expectIdentical(late, planBatch(s, knots));
  }
}

TEST(OnlinePlanner, ReportsItsWindow) {
  auto of = [](Method m, int blockSize = 2) {
    PlannerSettings s;
    s.method = m;
    s.blockSize = blockSize;
    OnlinePlanner<double> p(s);
    return std::pair(p.blockSize(), p.lookahead());
  };
  EXPECT_EQ(of(Method::Linear), std::pair(1, 0));
  EXPECT_EQ(of(Method::Lspb), std::pair(1, 1));
  EXPECT_EQ(of(Method::Cubic), std::pair(2, 1));
  EXPECT_EQ(of(Method::Overlapped), std::pair(2, 0));
  EXPECT_EQ(of(Method::LinearCubic), std::pair(2, 2));
  EXPECT_EQ(of(Method::Block434), std::pair(3, 1));
  EXPECT_EQ(of(Method::SplineBlock, 5), std::pair(5, 1));
  EXPECT_EQ(of(Method::GlobalSpline), std::pair(0, 0));
}

TEST(OnlinePlanner, ThreeSegmentBlocksWaitForTheEndUnlessToldN) {
  const auto knots = test::makeKnots(test::shapes()[1], 11, 2.0);
  PlannerSettings s;
  s.method = Method::Block353;
  OnlinePlanner<double> blind(s), told(s, 11);
  for (const auto& k : knots) {
    blind.push(k);
    told.push(k);
  }
  EXPECT_FALSE(blind.hasPiece());
  EXPECT_EQ(blind.heldKnots(), 12);
  EXPECT_TRUE(told.hasPiece());
  EXPECT_LE(told.heldKnots(), 6);
  blind.finish();
  told.finish();
  std::vector<Piece<double>> a, b;
  while (blind.hasPiece()) a.push_back(blind.popPiece());
  while (told.hasPiece()) b.push_back(told.popPiece());
  test::expectIdentical(a, b);
}

TEST(OnlinePlanner, GenericNumberTypeGivesTheSamePieces) {
  const auto knots = test::makeKnots(test::shapes()[1], 12, 2.97);
  for (const MethodInfo& info : allMethods()) {
    SCOPED_TRACE(std::string(info.id));
    PlannerSettings s;
    s.method = info.method;
    if (info.method == Method::LspbCubic) s.alpha = 40.0;
    std::vector<JointKnot<Counted>> counted;
    for (const auto& k : knots) counted.push_back({k.t, {k.q[0], k.q[1]}});
    Counted::ops = 0;
    const auto generic = planBatch(s, counted);
    EXPECT_GT(Counted::ops, 0);
    const auto plain = planBatch(s, knots);
    ASSERT_EQ(generic.size(), plain.size());
    for (size_t i = 0; i < plain.size(); ++i) {
      EXPECT_EQ(generic[i].t0.x, plain[i].t0);
      EXPECT_EQ(generic[i].duration.x, plain[i].duration);
      for (int j = 0; j < kJoints; ++j)
        for (int k = 0; k <= kMaxDegree; ++k) EXPECT_EQ(generic[i].c[j][k].x, plain[i].c[j][k]);
    }
  }
}

}  // namespace
}  // namespace trajlab
