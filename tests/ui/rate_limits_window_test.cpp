// Issue 23 in the window: with robot.limits set, the plots mark where the current method first
// exceeds a velocity or acceleration limit (core's LimitCheck times), and "Time-scale to fit"
// applies the fit to the timing through an undoable edit, after which the method keeps every limit.

#include <QPushButton>

#include "compare/comparison_table.h"
#include "metrics/limit_fit.h"
#include "plan/method.h"
#include "window_fixture.h"

namespace trajlab {
namespace {

class RateLimitsWindowTest : public WindowTest {
 protected:
  // The paper example's own method against limits it exceeds in velocity.
  void setLimits() {
    pickMethod(Method::Cubic);
    Scenario s = project()->scenario();
    s.robot.rateLimitsDeg[0] = std::array<double, 2>{40, 40};
    s.robot.rateLimitsDeg[1] = std::array<double, 2>{2000, 2000};
    project()->edit(s, "limits");
    settle();
  }
};

TEST_F(RateLimitsWindowTest, ThePlotsMarkTheFirstExceedances) {
  setLimits();
  std::vector<std::tuple<int, int, double>> expected;
  for (const LimitCheck& c : shown().main.metrics.limitChecks)
    if (c.exceeded() && c.kind != RateKind::Jerk)
      expected.emplace_back(
          c.kind == RateKind::Velocity ? PlotPanel::Velocity : PlotPanel::Acceleration, c.joint,
          *c.firstExceeded);
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(window->plots()->rateLimitMarks(), expected);
}

TEST_F(RateLimitsWindowTest, TimeScaleToFitIsAnUndoableTimingEdit) {
  QPushButton* fit = window->comparison()->fitButton();
  EXPECT_TRUE(fit->isHidden());
  setLimits();
  ASSERT_FALSE(fit->isHidden());
  ASSERT_TRUE(fit->isEnabled());
  const Scenario before = project()->scenario();
  const LimitFit expected = fitLimits(shown().main.metrics);
  ASSERT_TRUE(expected.possible);
  fit->click();
  settle();
  EXPECT_EQ(project()->scenario().timing.speed, before.timing.speed / expected.scale);
  for (const LimitCheck& c : shown().main.metrics.limitChecks) EXPECT_FALSE(c.exceeded());
  EXPECT_TRUE(window->plots()->rateLimitMarks().empty());
  project()->undoStack()->undo();
  settle();
  EXPECT_EQ(project()->scenario(), before);
}

}  // namespace
}  // namespace trajlab
