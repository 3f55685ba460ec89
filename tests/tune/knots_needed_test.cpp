// Knots needed per method for the same accuracy: on the paper's example every method's n meets
// the tolerance, n − 1 misses it (checked by planning both n independently), n is the smallest
// found by the full scan, and the n values are those `trajlab-cli knots` finds per method.

#include <gtest/gtest.h>

#include <map>

#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method.h"
#include "plan/method_info.h"
#include "scenario/scenario_file.h"
#include "support/cli_run.h"
#include "support/error_of.h"
#include "tune/knots_needed.h"

namespace trajlab {
namespace {

// The maximum time-synchronous Cartesian path error of `method` on `base` at n segments [m].
double errorAt(const Scenario& base, Method method, int n) {
  Scenario s = base;
  s.knots.mode = KnotSpec::Mode::Segments;
  s.knots.segments = n;
  s.planner.method = method;
  return planMethod(prepare(s)).metrics.cartesianError.max;
}

TEST(KnotsNeeded, PaperExampleAtAMillimetre) {
  const Scenario paper = loadScenario(kPaper);
  const AccuracyGoal goal{0.1, KnotSpec::ErrorKind::TimeSynchronous};
  const std::vector<Method> methods{Method::Linear,  Method::Cubic, Method::Overlapped,
                                    Method::Lspb,    Method::Bbpb,  Method::LinearOverlapped,
                                    Method::Block434};
  const std::vector<MethodKnots> found = knotsNeeded(paper, goal, methods);
  ASSERT_EQ(found.size(), methods.size());
  // The n `trajlab-cli knots --set knots.mode=deviation --set knots.tolerance_cm=0.1` gives.
  const std::map<Method, int> expected{{Method::Linear, 12},     {Method::Cubic, 37},
                                       {Method::Overlapped, 45}, {Method::Lspb, 23},
                                       {Method::Bbpb, 34},       {Method::LinearOverlapped, 7},
                                       {Method::Block434, 11}};
  for (size_t i = 0; i < methods.size(); ++i) {
    const MethodKnots& k = found[i];
    SCOPED_TRACE(methodInfo(methods[i]).id);
    EXPECT_EQ(k.method, methods[i]);
    ASSERT_TRUE(k.search) << k.error;
    EXPECT_TRUE(k.error.empty());
    const KnotSearch& s = *k.search;
    EXPECT_EQ(s.n, expected.at(methods[i]));
    EXPECT_EQ(s.method, methods[i]);
    EXPECT_EQ(s.spec.s, paper.knots.s);  // the scenario's s
    EXPECT_TRUE(s.smallest());           // the full scan reached it
    // n meets the tolerance and n − 1 does not, planned here as Segments scenarios.
    EXPECT_DOUBLE_EQ(errorAt(paper, methods[i], s.n), s.errorAtN);
    EXPECT_LE(s.errorAtN, 0.001);
    ASSERT_TRUE(s.errorBelow);
    EXPECT_DOUBLE_EQ(errorAt(paper, methods[i], s.n - 1), *s.errorBelow);
    EXPECT_GT(*s.errorBelow, 0.001);
  }
}

TEST(KnotsNeeded, TheGeometricErrorIsTheOneBounded) {
  const Scenario paper = loadScenario(kPaper);
  const MethodKnots k =
      knotsNeeded(paper, {0.1, KnotSpec::ErrorKind::Geometric}, {Method::Cubic}).front();
  ASSERT_TRUE(k.search) << k.error;
  EXPECT_EQ(k.search->spec.error, KnotSpec::ErrorKind::Geometric);
  Scenario at = paper;
  at.knots.mode = KnotSpec::Mode::Segments;
  at.knots.segments = k.search->n;
  at.planner.method = Method::Cubic;
  EXPECT_DOUBLE_EQ(planMethod(prepare(at)).metrics.geometricCartesianError.max, k.search->errorAtN);
  EXPECT_LE(k.search->errorAtN, 0.001);
}

TEST(KnotsNeeded, AMethodThatCannotRunSaysWhy) {
  // A path the arm cannot reach: every method says so (no n changes it).
  Scenario far = loadScenario(kPaper);
  far.path.points = {Vec2(2.0, 0.0), Vec2(2.0, 0.1)};  // beyond l1 + l2 = 0.656 m
  const std::vector<MethodKnots> found =
      knotsNeeded(far, {0.1, KnotSpec::ErrorKind::TimeSynchronous}, {Method::Lspb, Method::Cubic});
  ASSERT_EQ(found.size(), 2u);
  for (const MethodKnots& k : found) {
    EXPECT_FALSE(k.search);
    EXPECT_NE(k.error.find("reach"), std::string::npos) << k.error;
  }
}

TEST(KnotsNeeded, ABadToleranceIsRefusedForAll) {
  EXPECT_EQ(errorOf([] {
              knotsNeeded(loadScenario(kPaper), {0, KnotSpec::ErrorKind::TimeSynchronous},
                          {Method::Lspb});
            }),
            "knots.tolerance_cm = 0 must be positive [cm]");
}

TEST(KnotsNeeded, ACancelledTokenStopsTheSearch) {
  CancelToken token;
  token.cancel();
  EXPECT_THROW(knotsNeeded(loadScenario(kPaper), {}, {Method::Lspb}, &token), Cancelled);
}

TEST(KnotsNeeded, ReportsTheFractionOfMethodsDone) {
  std::vector<double> heard;
  CancelToken token([&](double f) { heard.push_back(f); });
  knotsNeeded(loadScenario(kPaper), {}, {Method::Linear, Method::Lspb}, &token);
  EXPECT_EQ(heard, (std::vector<double>{0.5, 1.0}));
}

}  // namespace
}  // namespace trajlab
