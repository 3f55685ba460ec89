// The timer interrupt's side: entries executed exactly, the axis limits (the rule link's
// pulseLimits states), and the safe stops (underrun, axis limit, E-stop input, STOP) ramping
// down within the deceleration from the very period that finds them.

#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "board/motion.h"
#include "link/pulse_limits.h"

namespace trajlab::board_test {
namespace {

using board::Motion;

struct Run {
  std::vector<std::array<int, 2>> periods;
};

// Motion configured for `runLength` entries with `accel` [pulses/s²] on both axes.
void configure(Motion& motion, std::uint32_t runLength, std::uint32_t accel = 2000000,
               std::int32_t start = 0) {
  board::AxisSetup axes[2];
  for (auto& axis : axes) axis = {start, 100000, accel};
  motion.configure(axes, runLength);
}

// `periods` periods of the interrupt, their pulses.
std::vector<std::array<int, 2>> periods(Motion& motion, int count, bool estop = false) {
  std::vector<std::array<int, 2>> out;
  for (int i = 0; i < count; ++i) {
    int16_t pulses[2];
    motion.period(estop, pulses);
    out.push_back({pulses[0], pulses[1]});
  }
  return out;
}

// A ramp up to `top` pulses a period by one pulse a period, `hold` periods at it.
void fillRampUp(Motion& motion, int top, int hold) {
  for (int p = 1; p <= top; ++p)
    motion.ring().push(static_cast<int16_t>(p), static_cast<int16_t>(-p));
  for (int i = 0; i < hold; ++i)
    motion.ring().push(static_cast<int16_t>(top), static_cast<int16_t>(-top));
}

// Consecutive periods within the change limit, and each within the rate limit.
void expectWithinLimits(const std::vector<std::array<int, 2>>& run,
                        const board::AxisLimits& limits) {
  std::array<int, 2> previous{0, 0};
  for (std::size_t k = 0; k < run.size(); ++k)
    for (int i = 0; i < 2; ++i) {
      EXPECT_LE(std::abs(run[k][i]), limits.maxPulses) << "period " << k;
      EXPECT_LE(std::abs(run[k][i] - previous[i]), limits.maxChange) << "period " << k;
      previous[i] = run[k][i];
    }
}

TEST(BoardMotion, AxisLimitsAreTheLinksRule) {
  const std::uint32_t rates[] = {1, 999, 1000, 1001, 50000, 100000};
  const std::uint32_t accels[] = {1, 999999, 1000000, 1000001, 2000000, 32000000};
  for (std::uint32_t rate : rates)
    for (std::uint32_t accel : accels) {
      const board::AxisLimits board = board::axisLimits(rate, accel);
      const PulseLimits link = pulseLimits(rate, accel, board::kTimerPeriodUs);
      EXPECT_EQ(board.maxPulses, link.maxPulses) << rate;
      EXPECT_EQ(board.maxChange, link.maxChange) << accel;
      // The stop step is accel·dt² exactly, in micropulses.
      EXPECT_EQ(board.stopStep.whole * std::uint64_t{1000000} + board.stopStep.micro,
                std::uint64_t{accel} * board::kTimerPeriodUs * board::kTimerPeriodUs / 1000000);
    }
}

TEST(BoardMotion, ExecutesEveryEntryThenRests) {
  Motion motion;
  configure(motion, 4, 2000000, 100);
  for (int16_t p : {1, 2, 3, 1}) motion.ring().push(p, static_cast<int16_t>(-p));
  motion.start();
  const auto run = periods(motion, 6);
  EXPECT_EQ(run,
            (std::vector<std::array<int, 2>>{{1, -1}, {2, -2}, {3, -3}, {1, -1}, {0, 0}, {0, 0}}));
  const Motion::Snapshot s = motion.snapshot();
  EXPECT_EQ(s.phase, Motion::kRest);
  EXPECT_FALSE(s.faulted);
  EXPECT_EQ(s.faults, 0);
  EXPECT_EQ(s.executed, 4u);
  EXPECT_EQ(s.counts[0], 107);
  EXPECT_EQ(s.counts[1], 93);
}

TEST(BoardMotion, AnEmptyRingWhileRunningIsAnUnderrunRampedDown) {
  Motion motion;
  configure(motion, 1000, 1000000);  // 1 pulse/period² of deceleration
  fillRampUp(motion, 20, 10);
  motion.start();
  auto run = periods(motion, 30);
  const auto ramp = periods(motion, 40);
  run.insert(run.end(), ramp.begin(), ramp.end());
  const Motion::Snapshot s = motion.snapshot();
  EXPECT_EQ(s.faults, board::kFaultUnderrun);
  EXPECT_EQ(s.phase, Motion::kRest);
  EXPECT_TRUE(s.faulted);
  // The period that found the ring empty emits the ramp's first step: 19 after 20.
  EXPECT_EQ(run[30][0], 19);
  EXPECT_EQ(run[30][1], -19);
  expectWithinLimits(run, board::axisLimits(100000, 1000000));
  // Every pulse emitted is counted.
  long sum = 0;
  for (const auto& p : run) sum += p[0];
  EXPECT_EQ(s.counts[0], sum);
}

TEST(BoardMotion, AnEntryBeyondALimitIsNotExecuted) {
  Motion motion;
  configure(motion, 100, 1000000);  // a change of at most 2 a period
  for (int16_t p : {1, 2, 6}) motion.ring().push(p, 0);
  motion.start();
  const auto run = periods(motion, 5);
  EXPECT_EQ(run[0][0], 1);
  EXPECT_EQ(run[1][0], 2);
  EXPECT_EQ(run[2][0], 1);  // the ramp from 2, not the 6
  EXPECT_EQ(motion.snapshot().faults, board::kFaultAxisLimit);
  EXPECT_EQ(motion.snapshot().executed, 2u);
}

TEST(BoardMotion, TheLastEntryMustEndWithinTheChangeOfRest) {
  Motion motion;
  configure(motion, 4, 1000000);
  for (int16_t p : {2, 4, 6, 8}) motion.ring().push(p, 0);
  motion.start();
  periods(motion, 20);
  EXPECT_EQ(motion.snapshot().faults, board::kFaultAxisLimit);
  EXPECT_TRUE(motion.snapshot().faulted);
}

TEST(BoardMotion, StopRampsDownAtTheConfiguredDecelerationAndEndsStopped) {
  Motion motion;
  const std::uint32_t accel = 250000;  // a quarter pulse/period²
  configure(motion, 10000, accel);
  fillRampUp(motion, 8, 400);
  motion.start();
  auto run = periods(motion, 20);
  motion.requestStop(0);
  const auto ramp = periods(motion, 60);
  run.insert(run.end(), ramp.begin(), ramp.end());
  const Motion::Snapshot s = motion.snapshot();
  EXPECT_EQ(s.phase, Motion::kRest);
  EXPECT_FALSE(s.faulted);
  EXPECT_EQ(s.faults, 0);
  expectWithinLimits(run, board::axisLimits(100000, accel));
  // 8 pulses a period falling a quarter a period: 32 periods to rest, the first the one after
  // the request (7.75), the last emitting 0.
  EXPECT_EQ(run[20][0], 7);
  int last = 20;
  for (std::size_t k = 20; k < run.size(); ++k)
    if (run[k][0] != 0) last = static_cast<int>(k);
  EXPECT_EQ(last, 20 + 30);
  EXPECT_EQ(run.back()[0], 0);
  // Every pulse of the ramp counted: the rates 7.75, 7.5, … 0.25 sum to 124.
  long sum = 0;
  for (std::size_t k = 20; k < run.size(); ++k) sum += run[k][0];
  EXPECT_EQ(sum, 124);
  // The ring's entries are discarded.
  EXPECT_EQ(motion.ring().fill(), 0);
}

// The pulses a safe stop from `p` a period emits at deceleration `accel`, up to rest.
std::vector<int> rampFrom(int p, std::uint32_t accel) {
  Motion motion;
  configure(motion, 1000, accel);
  const int change = board::axisLimits(100000, accel).maxChange;
  std::vector<int16_t> up;
  for (int q = change; q < p; q += change) up.push_back(static_cast<int16_t>(q));
  up.push_back(static_cast<int16_t>(p));
  for (int16_t q : up) motion.ring().push(q, 0);
  motion.start();
  periods(motion, static_cast<int>(up.size()));
  motion.requestStop(0);
  std::vector<int> out;
  while (out.size() < 100) {
    int16_t pulses[2];
    motion.period(false, pulses);
    out.push_back(pulses[0]);
    if (motion.snapshot().phase == Motion::kRest) break;
  }
  return out;
}

TEST(BoardMotion, TheRampIsTheSpecsExactArithmetic) {
  // resources/protocol/trajlab-controller-protocol.md, START, STOP, ESTOP: the examples.
  EXPECT_EQ(rampFrom(10, 3000000), (std::vector<int>{7, 4, 1, 0}));
  EXPECT_EQ(rampFrom(2, 100000),
            (std::vector<int>{1, 2, 2, 2, 1, 1, 2, 1, 1, 1, 1, 1, 0, 1, 1, 0, 0, 0, 1, 0}));
}

TEST(BoardMotion, TheEstopInputStopsWithTheEstopFault) {
  Motion motion;
  configure(motion, 1000, 2000000);
  fillRampUp(motion, 10, 100);
  motion.start();
  periods(motion, 20);
  const auto ramp = periods(motion, 20, true);
  EXPECT_EQ(ramp.front()[0], 8);  // 10 falling by 2 in the period that saw the input
  EXPECT_EQ(motion.snapshot().faults, board::kFaultEstop);
  EXPECT_TRUE(motion.snapshot().faulted);
  EXPECT_EQ(motion.snapshot().phase, Motion::kRest);
}

TEST(BoardMotion, AFaultOutranksAStopUnderWay) {
  Motion motion;
  configure(motion, 1000, 250000);
  fillRampUp(motion, 2, 100);
  motion.start();
  periods(motion, 5);
  motion.requestStop(0);
  periods(motion, 1);
  motion.requestStop(board::kFaultLinkLoss);
  periods(motion, 1, true);
  periods(motion, 40);
  EXPECT_TRUE(motion.snapshot().faulted);
  EXPECT_EQ(motion.snapshot().faults, board::kFaultLinkLoss | board::kFaultEstop);
}

}  // namespace
}  // namespace trajlab::board_test
