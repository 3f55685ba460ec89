// The emulated controller's state machine, frame by frame: sequences and duplicates, the NAK
// reasons, credit, and safe stops whose deceleration stays within the axis limit.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "emulator/controller.h"
#include "support/error_of.h"

namespace trajlab {
namespace {

class ControllerTest : public ::testing::Test {
 protected:
  ControllerTest()
      : controller_(hardware(), [this](const std::string& line) { log_.push_back(line); }) {}

  static Hello hardware() {
    Hello hello = emulatedHardware();
    hello.bufferCapacity = 600;
    return hello;
  }

  // CONFIG for a tick run of `ticks` periods, numbered `sequence`, both axes `axis`.
  static Config tickRun(std::uint32_t ticks, AxisConfig axis = {1000, 240000, 32000000}) {
    Config config;
    config.mode = StreamMode::Ticks;
    config.linkTimeoutMs = 500;
    config.runLength = ticks;
    config.axes = {axis, axis};
    return config;
  }
  void configure(std::uint32_t ticks, std::uint16_t sequence = 100) {
    send({MessageType::Config, sequence, encodePayload(tickRun(ticks))});
  }

  // Whether the log has `line`.
  bool logged(const std::string& line) const {
    return std::find(log_.begin(), log_.end(), line) != log_.end();
  }

  // TICKS from `first`, every period `pulses` on both axes.
  Frame ticks(std::uint16_t sequence, std::uint32_t first, std::vector<std::int16_t> pulses) {
    Ticks message{first, {}};
    for (std::int16_t p : pulses) message.pulses.push_back({p, static_cast<std::int16_t>(-p)});
    return {MessageType::Ticks, sequence, encodePayload(message)};
  }

  void send(const Frame& frame) { controller_.receive(frame); }

  // The answers since the last call, ACK and NAK only.
  std::vector<Frame> answers() {
    std::vector<Frame> out;
    for (Frame& frame : controller_.takeOutput())
      if (frame.type == MessageType::Ack || frame.type == MessageType::Nak) out.push_back(frame);
    return out;
  }

  // A ramp from rest up to `top` pulses a period in steps of `step`, `hold` periods at the top.
  static std::vector<std::int16_t> ramp(int top, int step, int hold) {
    std::vector<std::int16_t> pulses;
    for (int p = step; p < top; p += step) pulses.push_back(static_cast<std::int16_t>(p));
    pulses.insert(pulses.end(), hold, static_cast<std::int16_t>(top));
    return pulses;
  }

  std::vector<std::string> log_;
  ControllerEmulator controller_;
};

TEST_F(ControllerTest, ADuplicateIsAcknowledgedAndNotExecutedTwice) {
  configure(1000);
  ASSERT_EQ(answers().size(), 1u);
  send(ticks(101, 0, {1, 2, 3}));
  send(ticks(101, 0, {1, 2, 3}));  // its ACK was lost: sent again
  const std::vector<Frame> out = answers();
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1].type, MessageType::Ack);
  EXPECT_EQ(decodeAck(out[1].payload).sequence, 101);
  EXPECT_EQ(controller_.status().bufferFill, 3u);
  EXPECT_EQ(controller_.totals().duplicates, 1);
}

// A resent CONFIG (its ACK lost, nothing accepted since) is acknowledged, not executed again.
TEST_F(ControllerTest, AResentConfigIsAcknowledgedAndNotExecutedAgain) {
  configure(1000);
  configure(1000);
  const std::vector<Frame> out = answers();
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1].type, MessageType::Ack);
  EXPECT_EQ(decodeAck(out[1].payload).sequence, 100);
  EXPECT_EQ(controller_.totals().duplicates, 1);
  send(ticks(101, 0, {1, 2, 3}));
  ASSERT_EQ(answers().size(), 1u);
  EXPECT_EQ(controller_.status().bufferFill, 3u);
}

TEST_F(ControllerTest, EachRefusalIsANakWithItsReasonAndTheExpectedNumber) {
  configure(10);
  answers();
  const auto nakOf = [&](const Frame& frame) {
    send(frame);
    const std::vector<Frame> out = answers();
    EXPECT_EQ(out.size(), 1u);
    EXPECT_EQ(out.back().type, MessageType::Nak);
    return decodeNak(out.back().payload);
  };
  Nak nak = nakOf(ticks(103, 0, {1}));  // 102 lost
  EXPECT_EQ(nak.reason, NakReason::OutOfSequence);
  EXPECT_EQ(nak.sequence, 101);
  EXPECT_EQ(nakOf(ticks(101, 5, {1})).reason, NakReason::BadPayload);  // not where the run is
  EXPECT_EQ(nakOf(ticks(101, 0, std::vector<std::int16_t>(11, 1))).reason,
            NakReason::BadPayload);  // beyond run_length
  EXPECT_EQ(nakOf({MessageType::Knots, 101, encodePayload(Knots{0, {Knot{}}})}).reason,
            NakReason::WrongMode);
  EXPECT_EQ(nakOf({MessageType::Ticks, 101, {1, 2, 3}}).reason, NakReason::BadPayload);
  // None of it was kept.
  EXPECT_EQ(controller_.status().bufferFill, 0u);
}

TEST_F(ControllerTest, MoreEntriesThanTheCreditAreRefusedWhole) {
  configure(2000);
  answers();
  std::uint16_t sequence = 101;
  for (std::uint32_t first = 0; first < 508; first += 254)
    send(ticks(sequence++, first, std::vector<std::int16_t>(254, 0)));
  EXPECT_EQ(controller_.status().bufferFree, 92u);
  answers();
  send(ticks(sequence, 508, std::vector<std::int16_t>(100, 0)));
  const std::vector<Frame> out = answers();
  ASSERT_EQ(out.size(), 1u);
  const Nak nak = decodeNak(out[0].payload);
  EXPECT_EQ(nak.reason, NakReason::NoCredit);
  EXPECT_EQ(nak.credit, 92u);
  EXPECT_EQ(controller_.status().bufferFill, 508u);
}

// Runs the timer until the controller is at rest; the pulses of each period per axis.
std::vector<std::array<std::int64_t, 2>> runToRest(ControllerEmulator& controller) {
  std::vector<std::array<std::int64_t, 2>> periods;
  Status before = controller.status();
  for (int n = 0; n < 100000 && controller.moving(); ++n) {
    controller.timerInterrupt();
    const Status after = controller.status();
    periods.push_back({after.pulses[0] - before.pulses[0], after.pulses[1] - before.pulses[1]});
    before = after;
  }
  return periods;
}

// Each period's pulses within `maxChange` of the previous one's (`from` before the first), and
// the last at rest.
void expectBoundedSteps(const std::vector<std::array<std::int64_t, 2>>& periods,
                        std::int64_t maxChange, std::array<std::int64_t, 2> from = {0, 0}) {
  std::array<std::int64_t, 2> previous = from;
  for (std::size_t k = 0; k < periods.size(); ++k)
    for (int i = 0; i < 2; ++i) {
      EXPECT_LE(std::llabs(periods[k][i] - previous[i]), maxChange) << "period " << k;
      previous[i] = periods[k][i];
    }
  EXPECT_EQ(periods.back()[0], 0);
  EXPECT_EQ(periods.back()[1], 0);
}

TEST_F(ControllerTest, AnUnderrunRampsEachAxisDownWithinItsDeceleration) {
  configure(5000);
  const std::vector<std::int16_t> pulses = ramp(200, 20, 200);
  send(ticks(101, 0, pulses));
  send({MessageType::Start, 102, {}});
  const std::vector<std::array<std::int64_t, 2>> periods = runToRest(controller_);
  EXPECT_EQ(controller_.state(), ControllerState::Faulted);
  EXPECT_EQ(controller_.status().faults, kFaultUnderrun);
  EXPECT_EQ(controller_.status().executedTicks, pulses.size());
  // 200 pulses a period brought to rest at 32 pulses a period per period: seven periods, the
  // first the one that found the buffer empty.
  EXPECT_EQ(periods.size(), pulses.size() + 7);
  expectBoundedSteps(periods, pulseLimits(240000, 32000000, 1000).maxChange);
  EXPECT_EQ(periods[pulses.size()][0], 168);
}

TEST_F(ControllerTest, ALinkLossWhileRunningIsASafeStop) {
  configure(5000);
  send(ticks(101, 0, ramp(200, 20, 200)));
  send({MessageType::Start, 102, {}});
  for (int n = 0; n < 100; ++n) controller_.timerInterrupt();
  controller_.linkLost("no frame for 500 ms");
  const std::vector<std::array<std::int64_t, 2>> periods = runToRest(controller_);
  EXPECT_EQ(controller_.status().faults, kFaultLinkLoss);
  EXPECT_EQ(controller_.state(), ControllerState::Faulted);
  EXPECT_EQ(periods.size(), 7u);
  expectBoundedSteps(periods, pulseLimits(240000, 32000000, 1000).maxChange, {200, -200});
}

TEST_F(ControllerTest, AnEntryBeyondTheAxisLimitIsNotExecuted) {
  configure(100);
  send(ticks(101, 0, {10, 20, 60}));  // 20 → 60 is a change of 40 > 33
  send({MessageType::Start, 102, {}});
  runToRest(controller_);
  EXPECT_EQ(controller_.status().faults, kFaultAxisLimit);
  EXPECT_EQ(controller_.status().executedTicks, 2u);
  // 10 and 20 executed; the period of 60 is the ramp's first: 20 − 32 is rest.
  EXPECT_EQ(controller_.status().pulses[0], 1030);
}

TEST_F(ControllerTest, EstopActsAtOnceWhateverItsNumber) {
  configure(1000);
  send(ticks(101, 0, ramp(100, 20, 200)));
  send({MessageType::Start, 102, {}});
  for (int n = 0; n < 50; ++n) controller_.timerInterrupt();
  controller_.takeOutput();
  send({MessageType::Estop, 7, {}});
  const std::vector<Frame> out = controller_.takeOutput();
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out.back().type, MessageType::Status);
  EXPECT_EQ(controller_.state(), ControllerState::Stopping);
  runToRest(controller_);
  EXPECT_EQ(controller_.state(), ControllerState::Faulted);
  EXPECT_EQ(controller_.status().faults, kFaultEstop);
}

TEST_F(ControllerTest, TheRunEndsStoppedAfterItsLastEntry) {
  configure(6);
  send(ticks(101, 0, {5, 10, 10, 10, 5, 0}));
  send({MessageType::Start, 102, {}});
  runToRest(controller_);
  EXPECT_EQ(controller_.state(), ControllerState::Stopped);
  EXPECT_EQ(controller_.status().pulses[0], 1040);
  EXPECT_EQ(controller_.status().pulses[1], 1000 - 40);
  EXPECT_EQ(controller_.status().lastSequence, 101);
}

// A new session's CONFIG opens it whatever its number: a host on a link that carried a session
// before (or a new host on the same controller) starts again from 0. It used to be taken for a
// resend when its number was behind the expected one: acknowledged, not executed, and every frame
// of the new run after it too, so the host saw ACKs and an old STATUS (a false "ok").
TEST_F(ControllerTest, ANewSessionsConfigOpensItWhateverItsNumber) {
  configure(3, 0);
  send(ticks(1, 0, {1, 2, 3}));
  send({MessageType::Start, 2, {}});
  runToRest(controller_);
  ASSERT_EQ(controller_.state(), ControllerState::Stopped);
  answers();
  configure(5, 0);  // the next session, from 0 again
  const std::vector<Frame> out = answers();
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].type, MessageType::Ack);
  EXPECT_EQ(controller_.state(), ControllerState::Configured);
  EXPECT_EQ(controller_.status().executedTicks, 0u);
  EXPECT_EQ(controller_.status().pulses[0], 1000);  // at the new session's start count
  EXPECT_EQ(controller_.totals().duplicates, 0);
  send(ticks(1, 0, {4, 5, 6, 7, 8}));
  ASSERT_EQ(answers().size(), 1u);
  EXPECT_EQ(controller_.status().bufferFill, 5u);
}

// CONFIG of a knot run of `runLength` knots, linear interpolation, axes at 0.
Config linearKnotRun(std::uint32_t runLength) {
  Config config;
  config.mode = StreamMode::Knots;
  config.method = 1;  // linear
  config.blendRatio = 0.25;
  config.blockSize = 1;
  config.runLength = runLength;
  for (auto& axis : config.axes) axis = {0, 240000, 32000000};
  return config;
}

// A knot time beyond the longest run (or before START) is refused by CPU #1 before CPU #2 plans
// towards it: a knot at 1.4e294 s once made CPU #2 plan every 1 ms period up to it, until the
// emulator ran out of memory (found by tests/fuzz emulator_link; seed knot-time-beyond-run).
TEST(TrajectoryTaskTest, AKnotTimeBeyondTheLongestRunIsRefusedBeforeItIsPlanned) {
  Config config = linearKnotRun(2);
  const Hello hello = emulatedHardware();
  TrajectoryTask task(config, hello);
  EXPECT_TRUE(task.acceptKnot({0, {0, 0}}));
  EXPECT_EQ(errorOf([&] {
              task.acceptKnot({1.437e294, {1, 1}});
            }),
            "time = 1.437e+294 s is not from 0 to 10000 s (a knot run lasts at most 10000000 "
            "timer periods)");
  EXPECT_EQ(errorOf([&] {
              task.acceptKnot({-1, {1, 1}});
            }),
            "time = -1 s is not from 0 to 10000 s (a knot run lasts at most 10000000 timer "
            "periods)");
  EXPECT_EQ(task.knotsBuffered(), 1u);
  // The controller answers such a KNOTS with a Plan fault, at rest, nothing planned.
  std::vector<std::string> log;
  ControllerEmulator controller(hello, [&](const std::string& line) { log.push_back(line); });
  controller.receive({MessageType::Config, 0, encodePayload(config)});
  controller.receive(
      {MessageType::Knots, 1, encodePayload(Knots{0, {Knot{0, {0, 0}}, Knot{1.437e294, {1, 1}}}})});
  EXPECT_EQ(controller.state(), ControllerState::Faulted);
  EXPECT_EQ(controller.status().faults, kFaultPlan);
  EXPECT_EQ(controller.status().bufferFill, 0u);
  EXPECT_NE(std::find(log.begin(), log.end(),
                      "fault Plan: knot 1: time = 1.437e+294 s is not from 0 to 10000 s (a knot "
                      "run lasts at most 10000000 timer periods)"),
            log.end());
}

// A knot run of more than limits::kMaxSegments segments is refused at CONFIG: run_length 2^31
// once overflowed the int the planner takes its segment count in (undefined behaviour; found by
// fuzzing the emulator link; seed knot-run-length-2p31).
TEST(TrajectoryTaskTest, ARunLengthBeyondTheLongestKnotRunIsRefusedAtConfig) {
  Config config = linearKnotRun(2147483648u);
  const Hello hello = emulatedHardware();
  EXPECT_EQ(errorOf([&] { TrajectoryTask(config, hello); }),
            "run_length = 2147483648 must be from 2 to 1000001 knots (at most 1000000 knot "
            "segments)");
  config.runLength = 1'000'001;
  EXPECT_EQ(errorOf([&] { TrajectoryTask(config, hello); }), "");
  // The controller answers such a CONFIG with a NAK, and stays idle.
  ControllerEmulator controller(hello);
  config.runLength = 2147483648u;
  controller.receive({MessageType::Config, 0, encodePayload(config)});
  const std::vector<Frame> out = controller.takeOutput();
  ASSERT_EQ(out.size(), 1u);
  ASSERT_EQ(out[0].type, MessageType::Nak);
  EXPECT_EQ(decodeNak(out[0].payload).reason, NakReason::BadPayload);
  EXPECT_EQ(controller.state(), ControllerState::Idle);
}

// The spec's rules a firmware author asked about (issue 22), one test each.

// A refused CONFIG changes nothing (spec, ACK/NAK): the session goes on and the NAK names the
// number it expects. A CONFIG refused while running, or for a bad field, used to set the expected
// number to its own, so the running session's next frame was out of sequence.
TEST_F(ControllerTest, ARefusedConfigChangesNothingAndItsNakNamesTheExpectedNumber) {
  configure(1000);
  send(ticks(101, 0, ramp(100, 20, 200)));
  answers();
  Config bad = tickRun(10, {0, 0, 32000000});  // max_pulse_rate 0
  send({MessageType::Config, 500, encodePayload(bad)});
  std::vector<Frame> out = answers();
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(decodeNak(out[0].payload), (Nak{102, NakReason::BadPayload, 600 - 204}));
  EXPECT_TRUE(
      logged("NAK CONFIG 500: max_pulse_rate[0] = 0 must be from 1 to the axis's 240000 "
             "pulses/s"));
  send({MessageType::Start, 102, {}});
  for (int n = 0; n < 10; ++n) controller_.timerInterrupt();
  answers();
  send({MessageType::Config, 0, encodePayload(tickRun(10))});
  out = answers();
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(decodeNak(out[0].payload).sequence, 103);
  EXPECT_EQ(decodeNak(out[0].payload).reason, NakReason::WrongState);
  EXPECT_TRUE(logged("NAK CONFIG 0: while moving: STOP first"));
  // The run goes on, and STOP at the number the NAK named stops it.
  EXPECT_EQ(controller_.state(), ControllerState::Running);
  send({MessageType::Stop, 103, {}});
  out = answers();
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].type, MessageType::Ack);
  EXPECT_EQ(controller_.state(), ControllerState::Stopping);
}

// In Idle a NAK names 0 (no number is expected); a refused CONFIG there leaves it at 0.
TEST_F(ControllerTest, InIdleTheNakNamesZero) {
  send({MessageType::Config, 9, {1, 2, 3}});  // not a CONFIG's size: BadPayload
  send(ticks(4, 0, {1}));
  const std::vector<Frame> out = answers();
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(decodeNak(out[0].payload), (Nak{0, NakReason::BadPayload, 600}));
  EXPECT_EQ(decodeNak(out[1].payload), (Nak{0, NakReason::WrongState, 600}));
  EXPECT_EQ(controller_.state(), ControllerState::Idle);
}

// A CONFIG of a mode the controller's HELLO does not announce is answered WrongMode (spec,
// HELLO): a tick-only board refuses knot mode.
TEST(ControllerModes, AConfigOfAModeNotAnnouncedIsWrongMode) {
  Hello ticksOnly = emulatedHardware();
  ticksOnly.modes = kModeTicks;
  std::vector<std::string> log;
  ControllerEmulator controller(ticksOnly, [&](const std::string& line) { log.push_back(line); });
  controller.receive({MessageType::Config, 0, encodePayload(linearKnotRun(3))});
  const std::vector<Frame> out = controller.takeOutput();
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(decodeNak(out[0].payload), (Nak{0, NakReason::WrongMode, 4096}));
  EXPECT_EQ(log.back(), "NAK CONFIG 0: knot mode, this controller runs ticks");
  EXPECT_EQ(controller.state(), ControllerState::Idle);
}

// The safe-stop ramp in the spec's exact arithmetic: from 2 pulses a period at a step of 0.1
// pulse (10^5 pulses/s^2, 1 ms), binary64 arithmetic put pulses in other periods.
TEST_F(ControllerTest, TheSafeStopRampIsTheSpecsExactArithmetic) {
  send({MessageType::Config, 100, encodePayload(tickRun(100, {0, 240000, 100000}))});
  send(ticks(101, 0, {1, 2}));
  send({MessageType::Start, 102, {}});
  const std::vector<std::array<std::int64_t, 2>> periods = runToRest(controller_);
  EXPECT_EQ(controller_.status().faults, kFaultUnderrun);
  std::vector<std::int64_t> axis0, axis1;
  for (const auto& period : periods) {
    axis0.push_back(period[0]);
    axis1.push_back(period[1]);
  }
  const std::vector<std::int64_t> ramp{1, 2, 2, 2, 1, 1, 2, 1, 1, 1, 1, 1, 0, 1, 1, 0, 0, 0, 1, 0};
  std::vector<std::int64_t> expected{1, 2};
  expected.insert(expected.end(), ramp.begin(), ramp.end());
  EXPECT_EQ(axis0, expected);
  for (std::int64_t& p : expected) p = -p;
  EXPECT_EQ(axis1, expected);
  // The spec's other example: 10 pulses a period at a step of 3.
  ControllerEmulator controller(hardware());
  Config config = tickRun(100, {0, 240000, 3000000});
  controller.receive({MessageType::Config, 0, encodePayload(config)});
  controller.receive(ticks(1, 0, {3, 6, 9, 10}));
  controller.receive({MessageType::Start, 2, {}});
  const std::vector<std::array<std::int64_t, 2>> ten = runToRest(controller);
  ASSERT_EQ(ten.size(), 8u);
  EXPECT_EQ((std::vector<std::int64_t>{ten[4][0], ten[5][0], ten[6][0], ten[7][0]}),
            (std::vector<std::int64_t>{7, 4, 1, 0}));
}

// executed_ticks counts entries executed, not the ramp's periods (spec, STATUS), and START after
// a fault counts on.
TEST_F(ControllerTest, ExecutedTicksCountsEntriesNotRampPeriods) {
  configure(5000);
  send(ticks(101, 0, ramp(200, 20, 10)));  // 19 entries
  send({MessageType::Start, 102, {}});
  const std::size_t periods = runToRest(controller_).size();
  EXPECT_EQ(periods, 19u + 7u);
  EXPECT_EQ(controller_.status().executedTicks, 19u);
  send(ticks(103, 19, {1, 2, 3}));
  send({MessageType::Start, 104, {}});
  runToRest(controller_);
  EXPECT_EQ(controller_.status().executedTicks, 22u);
}

// A run resumed after a fault starts from rest (spec, STATUS): its first entry is checked against
// 0 pulses before it, so a run stopped at speed faults AxisLimit again, the entry not executed.
TEST_F(ControllerTest, AResumeAtSpeedFaultsAxisLimitAtItsFirstEntry) {
  configure(5000);
  send(ticks(101, 0, ramp(200, 20, 10)));
  send({MessageType::Start, 102, {}});
  runToRest(controller_);
  ASSERT_EQ(controller_.status().faults, kFaultUnderrun);
  const std::int32_t held = controller_.status().pulses[0];
  send(ticks(103, 19, {200, 200}));
  send({MessageType::Start, 104, {}});
  runToRest(controller_);
  EXPECT_EQ(controller_.status().faults, kFaultAxisLimit);
  EXPECT_EQ(controller_.status().executedTicks, 19u);
  EXPECT_EQ(controller_.status().pulses[0], held);
  EXPECT_TRUE(
      logged("fault AxisLimit: axis 0 at tick 19: a change of 200 pulses between periods "
             "(from 0 to 200) is beyond max_pulse_accel (at most 33)"));
}

// CONFIG sets the counts to start_pulses, and says so when they change (spec, CONFIG): a CONFIG
// at (0, 0) after a run that held (1040, 960) used to reset them silently.
TEST_F(ControllerTest, ConfigSetsTheCountsAndSaysSoWhenTheyChange) {
  configure(6);
  send(ticks(101, 0, {5, 10, 10, 10, 5, 0}));
  send({MessageType::Start, 102, {}});
  runToRest(controller_);
  ASSERT_EQ(controller_.status().pulses, (std::array<std::int32_t, 2>{1040, 960}));
  send({MessageType::Config, 0, encodePayload(tickRun(6, {0, 240000, 32000000}))});
  EXPECT_EQ(controller_.status().pulses, (std::array<std::int32_t, 2>{0, 0}));
  EXPECT_EQ(log_.back().rfind("state", 0), 0u);  // the state change after it
  EXPECT_TRUE(logged("CONFIG sets the counts to (0, 0), they were (1040, 960)"));
  const std::size_t lines = log_.size();
  send({MessageType::Config, 10, encodePayload(tickRun(6, {0, 240000, 32000000}))});
  EXPECT_EQ(
      std::count_if(log_.begin() + static_cast<std::ptrdiff_t>(lines), log_.end(),
                    [](const std::string& line) { return line.rfind("CONFIG sets", 0) == 0; }),
      0);
}

// In knot mode the start knot must be at CONFIG's start_pulses (spec, CONFIG): a Plan fault
// before anything moves, naming both.
TEST(ControllerKnots, AStartKnotAwayFromStartPulsesIsAPlanFault) {
  std::vector<std::string> log;
  ControllerEmulator controller(emulatedHardware(),
                                [&](const std::string& line) { log.push_back(line); });
  Config config = linearKnotRun(3);
  config.axes = {AxisConfig{2000, 240000, 32000000}, AxisConfig{-1500, 240000, 32000000}};
  controller.receive({MessageType::Config, 0, encodePayload(config)});
  const double ppr = emulatedHardware().axes[0].pulsesPerRad;
  Knots knots{0, {{0, {0, 0}}, {0.5, {0.1, 0.1}}}};
  controller.receive({MessageType::Knots, 1, encodePayload(knots)});
  EXPECT_EQ(controller.state(), ControllerState::Faulted);
  EXPECT_EQ(controller.status().faults, kFaultPlan);
  EXPECT_NE(std::find(log.begin(), log.end(),
                      "fault Plan: knot 0: the start knot is at (0, 0) pulses, CONFIG's "
                      "start_pulses are (2000, -1500)"),
            log.end());
  // At the counts it is taken.
  controller.receive({MessageType::Config, 5, encodePayload(config)});
  knots.knots[0].position = {2000 / ppr, -1500 / ppr};
  controller.receive({MessageType::Knots, 6, encodePayload(knots)});
  EXPECT_EQ(controller.state(), ControllerState::Configured);
  EXPECT_EQ(controller.status().faults, 0);
}

// A duplicate's ACK carries the credit now, not its first ACK's (spec, ACK/NAK).
TEST_F(ControllerTest, ADuplicatesAckCarriesTheCreditNow) {
  configure(1000);
  send(ticks(101, 0, {1, 2, 3}));
  send(ticks(102, 3, {4, 5, 6, 7, 8}));
  send(ticks(101, 0, {1, 2, 3}));  // its ACK was lost
  const std::vector<Frame> out = answers();
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(decodeAck(out[1].payload), (Ack{101, 597}));
  EXPECT_EQ(decodeAck(out[2].payload), (Ack{102, 592}));
  EXPECT_EQ(decodeAck(out[3].payload), (Ack{101, 592}));
}

// A session outlives its link (spec, resending): a new link gets a HELLO, and the session goes on
// at last_accepted + 1.
TEST_F(ControllerTest, ASessionGoesOnOverANewLink) {
  configure(1000);
  send(ticks(101, 0, {1, 2, 3}));
  controller_.linkLost("link closed by the peer");
  controller_.linkUp();
  const std::vector<Frame> out = controller_.takeOutput();
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out.back().type, MessageType::Hello);
  EXPECT_EQ(controller_.state(), ControllerState::Configured);
  EXPECT_EQ(controller_.status().lastAccepted, 101);
  send(ticks(102, 3, {4}));
  const std::vector<Frame> more = answers();
  ASSERT_EQ(more.size(), 1u);
  EXPECT_EQ(decodeAck(more[0].payload).sequence, 102);
}

// What trajlab-ctl-sim announces (spec, HELLO): version 2, both modes, its name.
TEST(ControllerHello, TheEmulatorSendsHelloVersionTwoWithItsName) {
  ControllerEmulator controller(emulatedHardware());
  controller.linkUp();
  const std::vector<Frame> out = controller.takeOutput();
  ASSERT_EQ(out.size(), 1u);
  ASSERT_EQ(out[0].payload.size(), 60u);
  const Hello hello = decodeHello(out[0].payload);
  EXPECT_EQ(hello.protocolVersion, 2);
  EXPECT_EQ(hello.modes, kModesAll);
  EXPECT_EQ(hello.name, "trajlab-ctl-sim");
  EXPECT_DOUBLE_EQ(hello.axes[0].pulsesPerRad, 200000 / (2 * M_PI));
}

}  // namespace
}  // namespace trajlab
