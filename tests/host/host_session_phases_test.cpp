// A host session's state is two enums (host_session.h): the run's phase (Configuring, Filling,
// Running, Finishing, Finished) and the user's stop (None, StopAsked, StopSent, EstopAsked,
// EstopSent, EstopAnswered), where it used to be eight booleans. These walks drive a session
// against the scripted controller on a clock the test moves and check the phases it reports
// after every step: a whole run, a stop before START, an ESTOP after a STOP, a STOP after an
// ESTOP, and a NAK that sends START again. The acknowledged ticks the progress reports follow.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "emulator/controller.h"
#include "host/host_session.h"
#include "host/stream_job.h"
#include "scenario/scenario.h"
#include "support/paper_job.h"
#include "support/scripted_controller.h"

namespace trajlab {
namespace {

const Hello kHardware = emulatedHardware();

std::string name(SessionPhase phase) {
  switch (phase) {
    case SessionPhase::Configuring:
      return "Configuring";
    case SessionPhase::Filling:
      return "Filling";
    case SessionPhase::Running:
      return "Running";
    case SessionPhase::Finishing:
      return "Finishing";
    case SessionPhase::Finished:
      return "Finished";
  }
  return "?";
}

std::string name(StopPhase stop) {
  switch (stop) {
    case StopPhase::None:
      return "None";
    case StopPhase::StopAsked:
      return "StopAsked";
    case StopPhase::StopSent:
      return "StopSent";
    case StopPhase::EstopAsked:
      return "EstopAsked";
    case StopPhase::EstopSent:
      return "EstopSent";
    case StopPhase::EstopAnswered:
      return "EstopAnswered";
  }
  return "?";
}

// A session and the scripted controller, stepped 10 ms at a time; each step records the frames
// the host sent and the phases it reports after it (a phase recorded once while it lasts).
class Walk {
 public:
  explicit Walk(const ControllerScript& script = {})
      : session_(paperJob(), kHardware, {}, 0), controller_(kHardware, script) {
    record();
  }

  // One step: what the host sends, the controller's answers, time passing.
  void step() {
    for (const Frame& frame : session_.poll(now_)) {
      sent_.push_back(frame.type);
      for (const Frame& answer : controller_.receive(frame, now_)) session_.receive(answer, now_);
    }
    for (const Frame& answer : controller_.advance(now_)) session_.receive(answer, now_);
    now_ += 10;
    record();
  }
  // Steps until `done` (false when the session finished or 60 s passed first).
  template <class Done>
  bool stepUntil(Done done) {
    while (!done()) {
      if (session_.finished() || now_ > 60'000) return false;
      step();
    }
    return true;
  }

  // The user's stops, recorded as they change the stop's phase.
  void requestStop() {
    session_.requestStop();
    record();
  }
  void requestEstop() {
    session_.requestEstop();
    record();
  }

  const HostSession& session() const { return session_; }
  std::string phase() const { return name(session_.phase()); }
  std::string stop() const { return name(session_.stopPhase()); }
  const std::vector<std::string>& phases() const { return phases_; }
  const std::vector<std::string>& stops() const { return stops_; }
  long count(MessageType type) const { return std::count(sent_.begin(), sent_.end(), type); }

 private:
  void record() {
    if (phases_.empty() || phases_.back() != phase()) phases_.push_back(phase());
    if (stops_.empty() || stops_.back() != stop()) stops_.push_back(stop());
  }

  HostSession session_;
  ScriptedController controller_;
  std::int64_t now_ = 0;
  std::vector<MessageType> sent_;
  std::vector<std::string> phases_, stops_;
};

using Names = std::vector<std::string>;

TEST(HostSessionPhases, AWholeRunGoesThroughEveryPhaseInOrder) {
  Walk walk;
  EXPECT_EQ(walk.phase(), "Configuring");
  ASSERT_TRUE(walk.stepUntil([&] { return walk.session().finished(); }));
  EXPECT_TRUE(walk.session().report().ok) << walk.session().report().error;
  EXPECT_EQ(walk.phases(), (Names{"Configuring", "Filling", "Running", "Finishing", "Finished"}));
  EXPECT_EQ(walk.stops(), Names{"None"});
  EXPECT_EQ(walk.count(MessageType::Config), 1);
  EXPECT_EQ(walk.count(MessageType::Start), 1);
  EXPECT_EQ(walk.count(MessageType::Stop), 0);
  EXPECT_EQ(walk.count(MessageType::Estop), 0);
  // Every tick acknowledged at the end.
  EXPECT_EQ(walk.session().progress().ticksAccepted, paperJob().ticks.pulses.size());
}

// A STOP asked before CONFIG is acknowledged waits for it; START never goes out.
TEST(HostSessionPhases, AStopBeforeStartIsSentOnceConfiguredAndStartNever) {
  Walk walk;
  walk.requestStop();
  EXPECT_EQ(walk.phase(), "Configuring");
  EXPECT_EQ(walk.stop(), "StopAsked");
  walk.step();  // CONFIG out and acknowledged; STOP not yet
  EXPECT_EQ(walk.phase(), "Filling");
  EXPECT_EQ(walk.stop(), "StopAsked");
  EXPECT_EQ(walk.count(MessageType::Stop), 0);
  walk.stepUntil([&] { return walk.session().finished(); });
  EXPECT_EQ(walk.phases(), (Names{"Configuring", "Filling", "Finished"}));
  EXPECT_EQ(walk.stops(), (Names{"None", "StopAsked", "StopSent"}));
  EXPECT_EQ(walk.count(MessageType::Start), 0);
  EXPECT_EQ(walk.count(MessageType::Stop), 1);
  EXPECT_EQ(walk.count(MessageType::Ticks), 0);
  EXPECT_EQ(walk.session().report().error.rfind("stopped at tick 0 of 3172 (STOP)", 0), 0u)
      << walk.session().report().error;
  EXPECT_EQ(walk.session().progress().ticksAccepted, 0u);
}

// An ESTOP after a STOP the controller ignores supersedes it: sent at once, answered by the fault.
TEST(HostSessionPhases, AnEstopAfterAStopSupersedesIt) {
  ControllerScript deafToStop;
  deafToStop.heedsStop = false;
  Walk walk(deafToStop);
  ASSERT_TRUE(walk.stepUntil([&] { return walk.phase() == "Running"; }));
  walk.step();
  walk.requestStop();
  EXPECT_EQ(walk.stop(), "StopAsked");
  walk.step();
  EXPECT_EQ(walk.stop(), "StopSent");
  walk.requestEstop();
  EXPECT_EQ(walk.stop(), "EstopAsked");
  walk.requestStop();  // a STOP after it changes nothing
  EXPECT_EQ(walk.stop(), "EstopAsked");
  walk.step();
  EXPECT_EQ(walk.phase(), "Finished");
  EXPECT_EQ(walk.stops(), (Names{"None", "StopAsked", "StopSent", "EstopAsked", "EstopAnswered"}));
  EXPECT_EQ(walk.count(MessageType::Stop), 1);
  EXPECT_EQ(walk.count(MessageType::Estop), 1);
  EXPECT_EQ(walk.session().report().faults, std::vector<std::string>{"Estop"});
}

// A STOP after an ESTOP changes nothing: no STOP ever goes out, ESTOP goes again until answered.
TEST(HostSessionPhases, AStopAfterAnEstopChangesNothing) {
  ControllerScript deaf;
  deaf.heedsEstop = false;  // answers ESTOP with a STATUS of a controller still running
  Walk walk(deaf);
  ASSERT_TRUE(walk.stepUntil([&] { return walk.phase() == "Running"; }));
  walk.requestEstop();
  EXPECT_EQ(walk.stop(), "EstopAsked");
  walk.step();
  EXPECT_EQ(walk.stop(), "EstopSent");
  walk.requestStop();
  walk.requestEstop();
  EXPECT_EQ(walk.stop(), "EstopSent");
  for (int i = 0; i < 100; ++i) walk.step();  // 1 s: past every resend timeout
  EXPECT_EQ(walk.stop(), "EstopSent");
  EXPECT_FALSE(walk.session().finished());
  EXPECT_EQ(walk.count(MessageType::Stop), 0);
  EXPECT_GT(walk.count(MessageType::Estop), 1);
  EXPECT_EQ(walk.stops(), (Names{"None", "EstopAsked", "EstopSent"}));
}

// A NAK naming START: the session is Filling again and sends START anew.
TEST(HostSessionPhases, ANakNamingStartSendsItAgain) {
  HostSession session(paperJob(), kHardware, {}, 0);
  // CONFIG (sequence 0), acknowledged with room for the look-ahead (0.5 s: 500 ticks) alone.
  const std::vector<Frame> config = session.poll(0);
  ASSERT_EQ(config.size(), 1u);
  session.receive({MessageType::Ack, 0, encodePayload(Ack{0, 500})}, 1);
  EXPECT_EQ(session.phase(), SessionPhase::Filling);
  const std::vector<Frame> fill = session.poll(2);
  ASSERT_FALSE(fill.empty());
  ASSERT_EQ(fill.back().type, MessageType::Start) << "the look-ahead fits one poll";
  EXPECT_EQ(session.phase(), SessionPhase::Running);
  // Everything before START accepted, START not: expected next is START's number.
  const std::uint16_t start = fill.back().sequence;
  Nak nak;
  nak.sequence = start;
  nak.reason = NakReason::OutOfSequence;
  nak.credit = 0;  // no room for more entries: START alone goes
  session.receive({MessageType::Nak, 0, encodePayload(nak)}, 3);
  EXPECT_EQ(session.phase(), SessionPhase::Filling);
  EXPECT_EQ(session.progress().ticksAccepted, session.progress().entriesSent);
  const std::vector<Frame> again = session.poll(4);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again.front().type, MessageType::Start);
  EXPECT_EQ(again.front().sequence, start);
  EXPECT_EQ(session.phase(), SessionPhase::Running);
  EXPECT_EQ(session.stopPhase(), StopPhase::None);
}

// The ticks the progress counts as acknowledged: none until an ACK, then those it covers; in knot
// mode those that end by the last acknowledged knot's time.
TEST(HostSessionPhases, TheProgressCountsTheAcknowledgedTicks) {
  HostSession session(paperJob(), kHardware, {}, 0);
  session.poll(0);
  session.receive({MessageType::Ack, 0, encodePayload(Ack{0, kHardware.bufferCapacity})}, 1);
  const std::vector<Frame> fill = session.poll(2);
  ASSERT_GE(fill.size(), 2u);
  EXPECT_EQ(session.progress().ticksAccepted, 0u);
  ASSERT_EQ(fill.front().type, MessageType::Ticks);
  const std::size_t first = decodeTicks(fill.front().payload).pulses.size();
  session.receive({MessageType::Ack, 0, encodePayload(Ack{fill.front().sequence, 0})}, 3);
  EXPECT_EQ(session.progress().ticksAccepted, first);

  StreamSettings knots;
  knots.mode = StreamMode::Knots;
  const StreamJob job = makeStreamJob(paperExample(), knots, kHardware);
  const double period = kHardware.timerPeriodUs * 1e-6;
  ASSERT_GE(job.knots.size(), 3u);
  EXPECT_EQ(job.ticksOf(0), 0u);
  EXPECT_EQ(job.ticksOf(2), static_cast<std::size_t>(std::llround(job.knots[1].time / period)));
  EXPECT_EQ(job.ticksOf(job.knots.size()), job.ticks.pulses.size());
}

}  // namespace
}  // namespace trajlab
