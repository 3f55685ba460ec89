// The pipeline end to end: the paper example through every method.

#include <gtest/gtest.h>

#include "common/error.h"
#include "pipeline/compare.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method.h"
#include "plan/method_info.h"

namespace trajlab {
namespace {

TEST(Pipeline, EveryMethodRunsOnThePaperExampleAndHitsTheKnots) {
  const PreparedScenario prepared = prepare(paperExample());
  for (const MethodOutcome& o : compareMethods(prepared, everyMethod())) {
    ASSERT_TRUE(o.result) << methodInfo(o.method).id << ": " << o.error;
    const PlanResult& r = *o.result;
    EXPECT_EQ(r.samples.size(), prepared.reference.t.size());
    for (int k = 0; k <= prepared.knots.segments(); ++k) {
      const JointState s = r.trajectory.at(prepared.knots.time[k]);
      EXPECT_NEAR((s.q - prepared.knots.q[k]).norm(), 0, 1e-12)
          << methodInfo(o.method).id << " knot " << k;
    }
  }
}

TEST(Pipeline, LinearHasImpulsesAtEveryKnotOfThePaperExample) {
  const PlanResult r = planMethod(prepare(paperExample()), Method::Linear);
  for (const JointMetrics& jm : r.metrics.joints) {
    EXPECT_EQ(jm.impulses.size(), 9u);
    double sum = 0;
    for (const Impulse& i : jm.impulses) sum += i.dv;
    EXPECT_NEAR(sum, 0, 1e-12);  // from rest to rest
  }
}

TEST(Pipeline, MethodThatCannotRunGetsItsErrorInTheComparison) {
  Scenario s = paperExample();
  s.knots.segments = 2;
  const auto outcomes = compareMethods(prepare(s), {Method::Block434, Method::Linear});
  EXPECT_FALSE(outcomes[0].result);
  EXPECT_EQ(outcomes[0].error, "method 'block-434' needs at least 3 knot segments, got 2");
  EXPECT_TRUE(outcomes[1].result);
}

TEST(Pipeline, PathLeavingTheWorkspaceBetweenKnotsIsRefused) {
  Scenario s = paperExample();
  s.path.points = {Vec2(0.3, 0.3), Vec2(-0.3, -0.3)};  // a chord through the base
  s.knots.segments = 2;  // knots at both ends and at the middle (the base itself)
  s.knots.s = 1;
  try {
    prepare(s);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("path at s = ", 0), 0u) << e.what();
  }
}

TEST(Pipeline, TooManySamplesToStoreAreRefusedBeforeAnyIsMade) {
  Scenario s = paperExample();
  s.servoPeriod = 1e-6;  // 3.17 s at 1 µs: 3.2 million samples per method
  try {
    prepare(s);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "servo_period = 1e-06 s over a 3.17127 s path gives 3171272 samples per method, "
                 "more than the 1000000 TrajLab stores (raise the servo period, or stream: "
                 "trajlab-cli plan --stream)");
  }
}

}  // namespace
}  // namespace trajlab
