// The step audit on made-up pin edges: steps matched to the acknowledged entries on a common
// period grid, late and wrong-direction steps, overdue steps, the ends of matching (underrun,
// E-stop, a host that left) and the stop's periods.

#include "board_sim/step_audit.h"

#include <gtest/gtest.h>

namespace trajlab {
namespace {

constexpr std::uint32_t kHz = 16000000;
constexpr std::uint64_t T = 16000;  // 1 ms

// A run of `entries` acknowledged at cycle 0, the grid starting at `t0`.
struct AuditRun {
  StepAudit audit{kHz};
  explicit AuditRun(const std::vector<std::array<std::int16_t, 2>>& entries,
                    std::uint32_t length = 0) {
    audit.timerPeriod(T);
    audit.config(length ? length : static_cast<std::uint32_t>(entries.size()), {0, 0}, {1000, 1000},
                 100);
    audit.entries(0, entries, 0);
  }
  // A step pulse on `axis` at `cycle`, DIR at `positive` from well before.
  void step(std::size_t axis, std::uint64_t cycle, bool positive) {
    audit.dir(axis, positive, cycle - 100);
    audit.step(axis, true, cycle);
    audit.step(axis, false, cycle + 40);
  }
};

TEST(StepAudit, StepsInTheirPeriodsMatchExactly) {
  AuditRun run({{2, -1}, {1, 0}, {0, 1}});
  const std::uint64_t t0 = 1000;
  run.step(0, t0 + 4000, true);
  run.step(1, t0 + 8000, false);
  run.step(0, t0 + 12000, true);
  run.step(0, t0 + T + 8000, true);
  run.step(1, t0 + 2 * T + 8000, true);
  const StepTotals t = run.audit.totals();
  EXPECT_EQ(t.pulses, (std::array<std::int64_t, 2>{3, 0}));
  EXPECT_EQ(t.steps, t.pulses);
  EXPECT_EQ(t.matched, t.pulses);
  EXPECT_EQ(t.periods, 3u);
  EXPECT_EQ(t.lateSteps, 0u);
  EXPECT_EQ(t.wrongDirSteps, 0u);
  EXPECT_EQ(t.minStepWidthCycles, 40u);
  EXPECT_EQ(t.minDirSetupCycles, 100u);
  EXPECT_EQ(t.maxStepsInPeriod[0], 2);
  EXPECT_FALSE(t.stopped);
}

TEST(StepAudit, AStepOutsideItsPeriodIsLate) {
  AuditRun run({{2, 0}, {1, 0}, {1, 0}});
  run.step(0, 5000, true);
  run.step(0, 13000, true);  // t0 ∈ (−3000, 5000]
  run.step(0, 40000, true);  // entry 1 two periods on: t0 ∈ (8000, 24000]
  run.step(0, 2 * T + 4000, true);
  const StepTotals t = run.audit.totals();
  EXPECT_EQ(t.lateSteps, 1u);
  EXPECT_EQ(t.matched[0], 4);
}

TEST(StepAudit, AStepAgainstItsEntrysSignIsCounted) {
  AuditRun run({{-1, 0}});
  run.step(0, 5000, true);
  EXPECT_EQ(run.audit.totals().wrongDirSteps, 1u);
  EXPECT_EQ(run.audit.totals().pulses[0], 1);
}

TEST(StepAudit, StepsThatNeverCameAreOverdue) {
  AuditRun run({{3, 0}, {0, 0}, {0, 0}, {0, 0}, {1, 0}});
  run.step(0, 5000, true);
  run.step(0, 4 * T + 5000, true);  // entry 0's two other steps never came: this is one of them
  EXPECT_GE(run.audit.totals().lateSteps, 1u);
}

TEST(StepAudit, AnEntryAcknowledgedAfterItsPeriodBeganIsAnUnderrun) {
  StepAudit audit(kHz);
  audit.timerPeriod(T);
  audit.config(3, {0, 0}, {1000, 1000}, 100);
  audit.entries(0, {{1, 0}, {1, 0}}, 0);
  audit.dir(0, true, 100);
  audit.step(0, true, 5000);
  audit.step(0, false, 5040);
  audit.entries(2, {{1, 0}}, 3 * T);  // period 2 began at about 2·T
  audit.step(0, true, T + 5000);
  audit.step(0, false, T + 5040);
  audit.step(0, true, 2 * T + 5000);
  const StepTotals t = audit.totals();
  EXPECT_TRUE(t.stopped);
  EXPECT_STREQ(t.stopCause, "underrun");
  EXPECT_EQ(t.matched[0], 2);
  EXPECT_EQ(t.lateSteps, 0u);
}

TEST(StepAudit, AfterAnEstopTheStepsAreTheRampsPerPeriod) {
  AuditRun run({{4, 0}, {4, 0}, {4, 0}, {4, 0}, {4, 0}}, 100);
  for (std::uint64_t k = 0; k < 4; ++k) run.step(0, 2000 + k * 4000, true);
  run.audit.stopAt(T, "E-stop pin");
  for (std::uint64_t k = 0; k < 3; ++k) run.step(0, T + 2000 + k * 5000, true);
  run.step(0, 2 * T + 2000, true);
  const StepTotals t = run.audit.totals();
  EXPECT_TRUE(t.stopped);
  EXPECT_STREQ(t.stopCause, "E-stop pin");
  EXPECT_EQ(t.stopFromPulses[0], 4);  // the latest entry a step matched
  ASSERT_EQ(t.stopPeriods.size(), 2u);
  EXPECT_EQ(t.stopPeriods[0][0], 3);
  EXPECT_EQ(t.stopPeriods[1][0], 1);
  EXPECT_EQ(t.stopDistance[0], 4);
  EXPECT_EQ(t.pulses[0], 8);
  EXPECT_EQ(t.lateSteps, 0u);
  EXPECT_NEAR(t.stopDurationS, (2 * T + 2000 - T) / double(kHz), 1e-9);
}

TEST(StepAudit, AHostThatLeftEndsMatchingALinkTimeoutAfterItsLastByte) {
  AuditRun run({{1, 0}, {1, 0}}, 1000);
  run.audit.hostByte(100);
  run.audit.hostLeft();
  run.step(0, 5000, true);
  run.step(0, 100 + 100 * (kHz / 1000) + 2 * T + 5000, true);  // the 100 ms timeout and 2 periods
  const StepTotals t = run.audit.totals();
  EXPECT_TRUE(t.stopped);
  EXPECT_STREQ(t.stopCause, "host left");
  EXPECT_EQ(t.matched[0], 1);
}

TEST(StepAudit, AReportedStopTakesBackTheRampsLateSteps) {
  AuditRun run({{2, 0}, {2, 0}, {2, 0}, {2, 0}}, 100);
  run.step(0, 2000, true);
  run.step(0, 10000, true);
  run.step(0, T + 2000, true);  // the ramp: one step where two were planned
  run.step(0, 3 * T + 2000, true);
  EXPECT_GT(run.audit.totals().lateSteps, 0u);
  run.audit.stopAt(3 * T + 3000, "a stop the board reported", true, 3 * T);
  EXPECT_EQ(run.audit.totals().lateSteps, 0u);
  EXPECT_TRUE(run.audit.totals().stopped);
}

TEST(StepAudit, ANewConfigStartsANewRun) {
  AuditRun run({{1, 0}});
  run.step(0, 5000, true);
  run.audit.config(1, {0, 0}, {1000, 1000}, 100);
  run.audit.entries(0, {{-1, 0}}, 10 * T);
  run.step(0, 11 * T + 5000, false);
  const StepTotals t = run.audit.totals();
  EXPECT_EQ(t.runs, 2u);
  EXPECT_EQ(t.steps[0], 0);
  EXPECT_EQ(t.pulses[0], -1);
  EXPECT_EQ(t.matched[0], -1);
  EXPECT_EQ(t.lateSteps, 0u);
}

}  // namespace
}  // namespace trajlab
