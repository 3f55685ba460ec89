// The step generator's schedule: per period exactly the commanded count, evenly spread (the
// middles of n equal slices, to the cycle), every step inside its period, the first far enough
// from the period start for the DIR setup time and the last far enough from its end for the
// STEP pulse to end before the next period may change DIR.

#include <gtest/gtest.h>

#include <vector>

#include "board/board_limits.h"
#include "board/step_schedule.h"

namespace trajlab::board_test {
namespace {

using board::kPeriodCycles;

// The times the schedule of `steps` gives, from the period start [cycles].
std::vector<std::uint32_t> stepTimes(std::uint8_t steps) {
  board::StepSchedule s = board::planSteps(steps, kPeriodCycles);
  std::vector<std::uint32_t> times;
  for (std::uint8_t left = s.left; left > 0; --left) {
    times.push_back(s.next);
    board::advanceStep(s);
  }
  return times;
}

TEST(BoardStepSchedule, NoStepsForZero) {
  EXPECT_EQ(board::planSteps(0, kPeriodCycles).left, 0);
  EXPECT_TRUE(stepTimes(0).empty());
}

TEST(BoardStepSchedule, EveryCountIsTheMiddlesOfEqualSlices) {
  for (int n = 1; n <= board::kMaxStepsPerPeriod; ++n) {
    const auto times = stepTimes(static_cast<std::uint8_t>(n));
    ASSERT_EQ(times.size(), static_cast<std::size_t>(n)) << n << " steps";
    for (int j = 0; j < n; ++j)
      ASSERT_EQ(times[j], (2u * j + 1) * kPeriodCycles / (2u * n)) << "step " << j << " of " << n;
  }
}

TEST(BoardStepSchedule, StepsAreInsideTheirPeriodAndEvenlySpaced) {
  for (int n = 1; n <= board::kMaxStepsPerPeriod; ++n) {
    const auto times = stepTimes(static_cast<std::uint8_t>(n));
    const std::uint32_t slice = kPeriodCycles / n;
    // Half a slice of margin at both ends: DIR setup before the first, the pulse's end and DIR
    // hold after the last.
    EXPECT_GE(times.front(), slice / 2) << n;
    EXPECT_LE(times.back() + slice / 2, kPeriodCycles) << n;
    EXPECT_GE(times.front(), board::kDirSetupMinCycles) << n;
    EXPECT_LT(times.back() + board::kStepWidthMinCycles, kPeriodCycles) << n;
    for (std::size_t j = 1; j < times.size(); ++j) {
      const std::uint32_t gap = times[j] - times[j - 1];
      EXPECT_TRUE(gap == slice || gap == slice + 1) << n << " steps, gap " << gap;
    }
  }
}

TEST(BoardStepSchedule, TheFastestAxisLeavesTheStepPulseRoom) {
  // At the most steps a period, a step's high and low times both fit the interval.
  const auto times = stepTimes(board::kMaxStepsPerPeriod);
  EXPECT_GE(times[1] - times[0], 2 * board::kStepWidthMinCycles);
}

}  // namespace
}  // namespace trajlab::board_test
