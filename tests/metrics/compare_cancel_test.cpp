// Compare-all can be cancelled and reports its progress (the GUI plans large scenarios in the
// background with a progress bar and Cancel).

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <mutex>

#include "common/error.h"
#include "pipeline/compare.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method.h"

namespace trajlab {
namespace {

TEST(CompareCancel, ACancelledTokenStopsTheComparisonWithCancelledNotAnError) {
  const PreparedScenario prepared = prepare(paperExample());
  CancelToken token;
  token.cancel();
  EXPECT_THROW(compareMethods(prepared, everyMethod(), &token), Cancelled);
  try {
    compareMethods(prepared, everyMethod(), &token);
  } catch (const Error&) {
    ADD_FAILURE() << "a cancelled comparison must not look like bad input";
  } catch (const Cancelled&) {
  }
}

TEST(CompareCancel, ALargePrepareOrOneMethodStopsInsideItWentOnToTheEnd) {
  // A cancelled token stops prepare() of a 100 000-knot, million-sample scenario after its joint
  // path (before the knots and the reference), and one method before it is planned.
  Scenario big = paperExample();
  big.knots.segments = 100000;
  big.timing = {TimingSpec::Mode::Equal, 0, 0, 0.01};
  big.servoPeriod = 0.001;
  CancelToken token;
  token.cancel();
  EXPECT_THROW(prepare(big, &token), Cancelled);
  const PreparedScenario prepared = prepare(paperExample());
  EXPECT_THROW(planMethod(prepared, Method::Cubic, &token), Cancelled);
}

TEST(CompareCancel, ProgressReportsEveryMethodDoneUpToOne) {
  const PreparedScenario prepared = prepare(paperExample());
  std::mutex mutex;
  std::vector<double> fractions;
  const CancelToken token([&](double f) {
    const std::lock_guard lock(mutex);
    fractions.push_back(f);
  });
  const std::vector<Method> methods = everyMethod();
  const auto outcomes = compareMethods(prepared, methods, &token);
  ASSERT_EQ(outcomes.size(), methods.size());
  ASSERT_EQ(fractions.size(), methods.size());
  std::sort(fractions.begin(), fractions.end());
  for (size_t i = 0; i < fractions.size(); ++i)
    EXPECT_DOUBLE_EQ(fractions[i], static_cast<double>(i + 1) / methods.size());
}

TEST(CompareCancel, CancellingDuringTheComparisonStopsBeforeTheRemainingMethods) {
  const PreparedScenario prepared = prepare(paperExample());
  std::atomic<int> reports{0};
  CancelToken* self = nullptr;
  CancelToken token([&](double) {
    ++reports;
    self->cancel();
  });
  self = &token;
  const std::vector<Method> methods = everyMethod();
  EXPECT_THROW(compareMethods(prepared, methods, &token), Cancelled);
  // At most the methods already under way on the other workers finish after the first.
  EXPECT_LT(reports.load(), static_cast<int>(methods.size()));
}

}  // namespace
}  // namespace trajlab
