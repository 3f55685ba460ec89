// core/teach guided tour: every step says what it shows, in words and in numbers the planner
// gives, and applies exactly its settings.

#include "teach/guided_tour.h"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <set>

#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method.h"
#include "plan/method_info.h"

namespace trajlab {
namespace {

TEST(GuidedTour, EveryStepHasTextNamingItsMethod) {
  const std::vector<TourStep>& tour = guidedTour();
  ASSERT_GE(tour.size(), 5u);
  std::set<Method> methods;
  for (const TourStep& step : tour) {
    SCOPED_TRACE(step.title);
    EXPECT_FALSE(step.title.empty());
    EXPECT_GT(step.text.size(), 100u);
    const std::string name(methodInfo(step.method).name);
    EXPECT_NE(step.text.find(name), std::string::npos) << "the text does not name " << name;
    EXPECT_GE(step.s, 1.0);
    EXPECT_GE(step.segments, methodInfo(step.method).minSegments);
    methods.insert(step.method);
  }
  // The tour's subjects: linear, the cubic block, overlapping, the mixed methods.
  for (const Method m : {Method::Linear, Method::Cubic, Method::Overlapped, Method::LinearCubic,
                         Method::LinearOverlapped})
    EXPECT_TRUE(methods.count(m)) << methodInfo(m).id;
  // And what s does: at least two values of s for one method.
  std::set<double> sOfWinner;
  for (const TourStep& step : tour)
    if (step.method == Method::LinearOverlapped) sOfWinner.insert(step.s);
  EXPECT_GE(sOfWinner.size(), 3u);
}

TEST(GuidedTour, StartsFromThePaperExampleAndAppliesExactlyTheStepsSettings) {
  const Scenario start = tourStartScenario();
  EXPECT_EQ(start.name, "Paper Fig. 6: straight line x = 0.496 m");
  for (const TourStep& step : guidedTour()) {
    SCOPED_TRACE(step.title);
    Scenario expected = start;
    const Scenario applied = withTourStep(start, step);
    EXPECT_EQ(applied.planner.method, step.method);
    EXPECT_EQ(applied.knots.mode, KnotSpec::Mode::Segments);
    EXPECT_EQ(applied.knots.s, step.s);
    EXPECT_EQ(applied.knots.segments, step.segments);
    // Nothing else changes.
    expected.planner.method = step.method;
    expected.knots.s = step.s;
    expected.knots.segments = step.segments;
    EXPECT_TRUE(applied == expected);
  }
}

// The first "X.XXX cm" a step quotes is the largest (time-synchronous) Cartesian path error of
// the scenario the step sets; the "deg/s²" figures are θ2's largest acceleration at the s named
// with them (checked for the steps that quote one).
TEST(GuidedTour, TheNumbersItQuotesAreThePlannersOwn) {
  const Scenario start = tourStartScenario();
  const std::regex cm(R"((\d+\.\d+) cm)");
  int checked = 0;
  for (const TourStep& step : guidedTour()) {
    SCOPED_TRACE(step.title);
    std::smatch match;
    if (!std::regex_search(step.text, match, cm)) continue;
    const PlanResult r = planMethod(prepare(withTourStep(start, step)));
    EXPECT_NEAR(std::stod(match[1]), r.metrics.cartesianError.max * 100, 0.0005);
    ++checked;
  }
  EXPECT_GE(checked, 6);
  // 3-3…3 at s = 1, 2.97 and 5: 274, 673 and 1077 deg/s² on θ2.
  for (const auto& [s, acc] : {std::pair{1.0, 274.0}, {2.97, 673.0}, {5.0, 1077.0}}) {
    TourStep cubic{"", "", Method::Cubic, s, 8, TourView::Plots};
    const PlanResult r = planMethod(prepare(withTourStep(start, cubic)));
    EXPECT_NEAR(r.metrics.joints[1].maxAcc * 180 / M_PI, acc, 0.5) << "s = " << s;
  }
}

}  // namespace
}  // namespace trajlab
