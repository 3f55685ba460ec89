// The board's state machine driven with frames TrajLab's own codec encodes, its answers read
// back with that codec: the independent-host checks a firmware author makes (duplicates, out of
// sequence, beyond credit, a repeated CONFIG, underrun, link timeout, safe stops).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "board/board_limits.h"
#include "board_harness.h"

namespace trajlab::board_test {
namespace {

using Entries = std::vector<std::array<std::int16_t, 2>>;

// `count` entries of (p0, p1).
Entries constant(std::size_t count, std::int16_t p0, std::int16_t p1) {
  return Entries(count, {p0, p1});
}

// A harness with a session of `runLength` ticks configured at sequence 0, its answers taken.
struct Session : BoardHarness {
  explicit Session(std::uint32_t runLength, std::uint32_t linkTimeoutMs = 500) {
    replies();
    config(0, tickConfig(runLength, {2000, -1500}, linkTimeoutMs));
    const auto frames = replies();
    EXPECT_EQ(acks(frames).size(), 1u);
    EXPECT_EQ(lastStatus(frames).state, ControllerState::Configured);
  }
};

TEST(BoardController, GreetsWithAVersion2HelloOfTicksOnly) {
  BoardHarness board;
  const auto frames = board.replies();
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_EQ(frames[0].type, MessageType::Hello);
  ASSERT_EQ(frames[0].payload.size(), 60u);
  // TrajLab's codec reads it (and checks every field's rule).
  const Hello hello = decodeHello(frames[0].payload);
  EXPECT_EQ(hello.protocolVersion, 2);
  EXPECT_EQ(hello.modes, kModeTicks);
  EXPECT_EQ(hello.name, "mega2560-ramps");
  EXPECT_EQ(hello.timerPeriodUs, board::kTimerPeriodUs);
  EXPECT_EQ(hello.bufferCapacity, board::kBufferCapacity);
  for (const AxisInfo& axis : hello.axes) {
    EXPECT_NEAR(axis.pulsesPerRad, board::kStepsPerTurn / (2 * std::numbers::pi),
                board::kStepsPerTurn * 1e-11);
    EXPECT_EQ(axis.maxPulseRate, board::kMaxPulseRate);
    EXPECT_EQ(axis.maxPulseAccel, board::kMaxPulseAccel);
  }
}

TEST(BoardController, IdleSendsHeartbeatsAndAnswersOneWithHello) {
  BoardHarness board;
  board.replies();
  board.run(250);
  auto frames = board.replies();
  ASSERT_EQ(frames.size(), 2u);
  for (const Frame& f : frames) EXPECT_EQ(f.type, MessageType::Heartbeat);
  board.send({MessageType::Heartbeat, 0, encodePayload(Heartbeat{5})});
  frames = board.replies();
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].type, MessageType::Hello);
}

TEST(BoardController, ConfigEnablesTheDriversAndGivesTheWholeBuffer) {
  BoardHarness board;
  board.replies();
  EXPECT_FALSE(board.controller().driversEnabled());
  board.config(40, tickConfig(10));
  const auto frames = board.replies();
  const auto acks = BoardHarness::acks(frames);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].sequence, 40);
  EXPECT_EQ(acks[0].credit, board::kBufferCapacity);
  EXPECT_EQ(BoardHarness::lastStatus(frames).state, ControllerState::Configured);
  EXPECT_TRUE(board.controller().driversEnabled());
}

TEST(BoardController, RunsAWholeRunToStoppedWithTheCountsOfItsTicks) {
  Session board(600, 0);  // no link timeout: the host is silent while the run executes
  // A ramp up, a cruise and a ramp down, in frames of up to 254 ticks.
  Entries run;
  for (int p = 1; p <= 40; ++p)
    run.push_back({static_cast<std::int16_t>(p), static_cast<std::int16_t>(-p / 2)});
  while (run.size() < 560) run.push_back({40, -20});
  for (int p = 39; p >= 0; --p)
    run.push_back({static_cast<std::int16_t>(p), static_cast<std::int16_t>(-p / 2)});
  std::uint16_t sequence = 1;
  for (std::size_t first = 0; first < run.size(); first += 254) {
    const std::size_t count = std::min<std::size_t>(254, run.size() - first);
    board.ticks(sequence++, static_cast<std::uint32_t>(first),
                Entries(run.begin() + first, run.begin() + first + count));
  }
  board.command(MessageType::Start, sequence);
  auto frames = board.replies();
  EXPECT_EQ(BoardHarness::naks(frames).size(), 0u);
  EXPECT_EQ(BoardHarness::acks(frames).size(), 4u);
  board.run(700);
  frames = board.replies();
  const Status status = BoardHarness::lastStatus(frames);
  EXPECT_EQ(status.state, ControllerState::Stopped);
  EXPECT_EQ(status.faults, 0);
  EXPECT_EQ(status.executedTicks, 600u);
  EXPECT_EQ(status.lastSequence, 3);
  long sum0 = 0, sum1 = 0;
  for (const auto& e : run) sum0 += e[0], sum1 += e[1];
  EXPECT_EQ(status.pulses[0], 2000 + sum0);
  EXPECT_EQ(status.pulses[1], -1500 + sum1);
  // The timer interrupt emitted exactly the entries, in order.
  std::size_t k = 0;
  while (k < board.periods.size() && board.periods[k] == std::array<std::int16_t, 2>{0, 0}) ++k;
  ASSERT_GE(board.periods.size(), k + run.size());
  for (std::size_t j = 0; j < run.size(); ++j) ASSERT_EQ(board.periods[k + j], run[j]) << j;
  // STATUS came about every 100 ms while running, and the drivers are off at the end.
  int statuses = 0;
  for (const Frame& f : frames) statuses += f.type == MessageType::Status;
  EXPECT_GE(statuses, 7);
  EXPECT_FALSE(board.controller().driversEnabled());
}

TEST(BoardController, ADuplicateIsAckedAgainAndNeverExecutedTwice) {
  Session board(100);
  board.ticks(1, 0, constant(10, 1, 1));
  board.ticks(1, 0, constant(10, 1, 1));
  const auto frames = board.replies();
  const auto acks = BoardHarness::acks(frames);
  ASSERT_EQ(acks.size(), 2u);
  EXPECT_EQ(acks[0].sequence, 1);
  EXPECT_EQ(acks[1].sequence, 1);
  EXPECT_EQ(acks[1].credit, board::kBufferCapacity - 10);
  EXPECT_EQ(board.controller().counts().duplicates, 1);
}

TEST(BoardController, AFrameOutOfSequenceIsNakedWithTheExpectedNumber) {
  Session board(100);
  board.ticks(2, 0, constant(10, 1, 1));
  const auto naks = BoardHarness::naks(board.replies());
  ASSERT_EQ(naks.size(), 1u);
  EXPECT_EQ(naks[0].reason, NakReason::OutOfSequence);
  EXPECT_EQ(naks[0].sequence, 1);
  EXPECT_EQ(naks[0].credit, board::kBufferCapacity);
}

TEST(BoardController, TicksBeyondTheCreditAreRefusedWhole) {
  Session board(2000);
  std::uint16_t sequence = 1;
  std::uint32_t first = 0;
  for (; first + 254 <= board::kBufferCapacity; first += 254)
    board.ticks(sequence++, first, constant(254, 0, 0));
  const std::uint32_t room = board::kBufferCapacity - first;
  board.ticks(sequence, first, constant(room + 1, 0, 0));
  auto frames = board.replies();
  auto naks = BoardHarness::naks(frames);
  ASSERT_EQ(naks.size(), 1u);
  EXPECT_EQ(naks[0].reason, NakReason::NoCredit);
  EXPECT_EQ(naks[0].sequence, sequence);
  EXPECT_EQ(naks[0].credit, room);
  // Within the credit the same number is accepted.
  board.ticks(sequence, first, constant(room, 0, 0));
  frames = board.replies();
  ASSERT_EQ(BoardHarness::acks(frames).size(), 1u);
  EXPECT_EQ(BoardHarness::acks(frames)[0].credit, 0u);
}

TEST(BoardController, ARepeatedConfigIsAResendUntilSomethingIsAccepted) {
  Session board(100);
  board.config(0, tickConfig(100, {2000, -1500}));
  auto frames = board.replies();
  ASSERT_EQ(BoardHarness::acks(frames).size(), 1u);
  EXPECT_EQ(board.controller().counts().duplicates, 1);
  board.ticks(1, 0, constant(5, 1, 1));
  board.replies();
  // After TICKS, the same CONFIG opens a new session: the buffer is empty again.
  board.config(0, tickConfig(100, {2000, -1500}));
  frames = board.replies();
  ASSERT_EQ(BoardHarness::acks(frames).size(), 1u);
  EXPECT_EQ(BoardHarness::acks(frames)[0].credit, board::kBufferCapacity);
  EXPECT_EQ(board.controller().counts().duplicates, 1);
}

TEST(BoardController, AKnotModeConfigIsTheWrongMode) {
  BoardHarness board;
  board.replies();
  Config config = tickConfig(10);
  config.mode = StreamMode::Knots;
  config.method = 1;
  config.runLength = 2;
  board.config(0, config);
  const auto naks = BoardHarness::naks(board.replies());
  ASSERT_EQ(naks.size(), 1u);
  EXPECT_EQ(naks[0].reason, NakReason::WrongMode);
  EXPECT_EQ(board.controller().state(), board::State::Idle);
}

TEST(BoardController, AConfigBeyondTheBoardsLimitsIsABadPayload) {
  BoardHarness board;
  board.replies();
  Config config = tickConfig(10);
  config.axes[1].maxPulseRate = board::kMaxPulseRate + 1;
  board.config(0, config);
  const auto naks = BoardHarness::naks(board.replies());
  ASSERT_EQ(naks.size(), 1u);
  EXPECT_EQ(naks[0].reason, NakReason::BadPayload);
}

TEST(BoardController, ARefusedConfigChangesNothing) {
  Session board(100);
  board.ticks(1, 0, constant(5, 1, 1));
  board.replies();
  // A field outside its rule: the NAK names the number the session expects, which goes on.
  Config config = tickConfig(100);
  config.axes[0].maxPulseRate = 0;
  board.config(7, config);
  auto naks = BoardHarness::naks(board.replies());
  ASSERT_EQ(naks.size(), 1u);
  EXPECT_EQ(naks[0].reason, NakReason::BadPayload);
  EXPECT_EQ(naks[0].sequence, 2);
  EXPECT_EQ(naks[0].credit, board::kBufferCapacity - 5);
  EXPECT_EQ(board.controller().state(), board::State::Configured);
  // A NaN in an f64 field (knot mode's, ignored in tick mode, still a bad payload) and a method
  // in tick mode likewise.
  std::vector<std::uint8_t> payload = encodePayload(tickConfig(100));
  payload[12 + 6] = 0xF8;
  payload[12 + 7] = 0x7F;  // blend_ratio: a quiet NaN
  board.send({MessageType::Config, 8, payload});
  payload = encodePayload(tickConfig(100));
  payload[1] = 3;  // method
  board.send({MessageType::Config, 9, payload});
  naks = BoardHarness::naks(board.replies());
  ASSERT_EQ(naks.size(), 2u);
  for (const Nak& nak : naks) {
    EXPECT_EQ(nak.reason, NakReason::BadPayload);
    EXPECT_EQ(nak.sequence, 2);
  }
  board.ticks(2, 5, constant(5, 1, 1));
  EXPECT_EQ(BoardHarness::acks(board.replies()).size(), 1u);
}

TEST(BoardController, InIdleTheNakNamesSequence0) {
  BoardHarness board;
  board.replies();
  board.command(MessageType::Stop, 41);
  const auto naks = BoardHarness::naks(board.replies());
  ASSERT_EQ(naks.size(), 1u);
  EXPECT_EQ(naks[0].reason, NakReason::WrongState);
  EXPECT_EQ(naks[0].sequence, 0);
}

TEST(BoardController, AConfigWhileRunningIsTheWrongStateAndTheRunGoesOn) {
  Session board(1000);
  board.ticks(1, 0, constant(200, 1, 1));
  board.command(MessageType::Start, 2);
  board.run(10);
  board.replies();
  board.config(0, tickConfig(10));
  const auto naks = BoardHarness::naks(board.replies());
  ASSERT_EQ(naks.size(), 1u);
  EXPECT_EQ(naks[0].reason, NakReason::WrongState);
  EXPECT_EQ(naks[0].sequence, 3);
  EXPECT_EQ(board.controller().state(), board::State::Running);
}

TEST(BoardController, SequencedFramesBeforeConfigAreTheWrongState) {
  BoardHarness board;
  board.replies();
  board.ticks(0, 0, constant(1, 0, 0));
  const auto naks = BoardHarness::naks(board.replies());
  ASSERT_EQ(naks.size(), 1u);
  EXPECT_EQ(naks[0].reason, NakReason::WrongState);
}

TEST(BoardController, TicksThatDoNotContinueTheRunAreABadPayload) {
  Session board(100);
  board.ticks(1, 5, constant(5, 0, 0));
  const auto naks = BoardHarness::naks(board.replies());
  ASSERT_EQ(naks.size(), 1u);
  EXPECT_EQ(naks[0].reason, NakReason::BadPayload);
}

TEST(BoardController, AnUnderrunRampsDownAndReportsFaulted) {
  Session board(1000);
  Entries run;
  for (int p = 1; p <= 20; ++p) run.push_back({static_cast<std::int16_t>(p), 0});
  run.resize(100, {20, 0});
  board.ticks(1, 0, run);
  board.command(MessageType::Start, 2);
  board.run(200);
  const Status status = BoardHarness::lastStatus(board.replies());
  EXPECT_EQ(status.state, ControllerState::Faulted);
  EXPECT_EQ(status.faults, kFaultUnderrun);
  EXPECT_EQ(status.executedTicks, 100u);
  EXPECT_EQ(status.bufferFill, 0u);
  // The ramp: from 20 a period, within the change limit (accel 2e6: 3 a period).
  const auto limits = board::axisLimits(board::kMaxPulseRate, board::kMaxPulseAccel);
  long sum = 0;
  for (std::size_t k = 1; k < board.periods.size(); ++k) {
    EXPECT_LE(std::abs(board.periods[k][0] - board.periods[k - 1][0]), limits.maxChange);
    sum += board.periods[k][0];
  }
  EXPECT_EQ(status.pulses[0], 2000 + board.periods[0][0] + sum);
  EXPECT_FALSE(board.controller().driversEnabled());
  // The host may resume from the first entry not executed.
  board.ticks(3, 100, constant(10, 0, 0));
  board.command(MessageType::Start, 4);
  auto frames = board.replies();
  EXPECT_EQ(BoardHarness::acks(frames).size(), 2u);
  EXPECT_EQ(BoardHarness::lastStatus(frames).state, ControllerState::Running);
}

TEST(BoardController, SilenceBeyondTheLinkTimeoutWhileRunningIsALinkLoss) {
  Session board(5000, 200);
  board.ticks(1, 0, constant(254, 1, -1));
  board.command(MessageType::Start, 2);
  board.run(150);
  EXPECT_EQ(board.controller().state(), board::State::Running);
  board.run(100);
  const Status status = BoardHarness::lastStatus(board.replies());
  EXPECT_EQ(status.state, ControllerState::Faulted);
  EXPECT_EQ(status.faults, kFaultLinkLoss);
  // The stop came in the period after the timeout: 201 ms after the last frame.
  EXPECT_EQ(status.executedTicks, 201u);
}

TEST(BoardController, StopRampsDownWithinTheDecelerationToStopped) {
  Session board(5000);
  Entries run;
  for (int p = 3; p <= 39; p += 3)
    run.push_back({static_cast<std::int16_t>(p), static_cast<std::int16_t>(-p)});
  run.resize(250, {39, -39});
  board.ticks(1, 0, run);
  board.command(MessageType::Start, 2);
  board.run(100);
  board.command(MessageType::Stop, 3);
  board.run(100);
  const auto frames = board.replies();
  const Status status = BoardHarness::lastStatus(frames);
  EXPECT_EQ(status.state, ControllerState::Stopped);
  EXPECT_EQ(status.faults, 0);
  bool sawStopping = false;
  for (const Frame& f : frames)
    if (f.type == MessageType::Status)
      sawStopping |= decodeStatus(f.payload).state == ControllerState::Stopping;
  EXPECT_TRUE(sawStopping);
  // Every period's change within ceil(accel·dt²) + 1, and the ramp at most the accel: from 39 a
  // period at 2 pulses/period², 20 periods.
  const auto limits = board::axisLimits(board::kMaxPulseRate, board::kMaxPulseAccel);
  int ramp = 0;
  for (std::size_t k = 0; k < board.periods.size(); ++k) {
    if (k > 0) {
      EXPECT_LE(std::abs(board.periods[k][0] - board.periods[k - 1][0]), limits.maxChange);
    }
    ramp += board.periods[k][0] > 0 && board.periods[k][0] < 39;
  }
  EXPECT_EQ(ramp, 12 + 19);  // the ramp up's 3 … 36 and the ramp down's 37 … 1
}

TEST(BoardController, EstopIsAnsweredWithStatusAndEndsFaulted) {
  Session board(5000);
  board.ticks(1, 0, constant(200, 2, 2));
  board.command(MessageType::Start, 2);
  board.run(50);
  board.replies();
  board.send({MessageType::Estop, 77, {}});
  auto frames = board.replies();
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(decodeStatus(frames[0].payload).faults, kFaultEstop);
  board.run(10);
  frames = board.replies();
  const Status status = BoardHarness::lastStatus(frames);
  EXPECT_EQ(status.state, ControllerState::Faulted);
  EXPECT_EQ(status.faults, kFaultEstop);
}

TEST(BoardController, TheEstopInputEndsAConfiguredRunAndRefusesStart) {
  Session board(100);
  board.estop = true;
  board.run(1);
  auto frames = board.replies();
  EXPECT_EQ(BoardHarness::lastStatus(frames).state, ControllerState::Faulted);
  EXPECT_EQ(BoardHarness::lastStatus(frames).faults, kFaultEstop);
  EXPECT_FALSE(board.controller().driversEnabled());
  board.command(MessageType::Start, 1);
  const auto naks = BoardHarness::naks(board.replies());
  ASSERT_EQ(naks.size(), 1u);
  EXPECT_EQ(naks[0].reason, NakReason::WrongState);
}

}  // namespace
}  // namespace trajlab::board_test
