#pragma once
// A controller for host tests that answers but may never progress, on a clock the test moves: it
// speaks the protocol's answers (HELLO's values, ACK with credit, STATUS every 100 ms and on each
// change) and, as its script says, gives no credit, stays Configured after START, reports Running
// without executing, never reports the end of the run, or acknowledges STOP and ESTOP and goes
// on. A well-behaved script is a controller that runs a tick-mode run in real time, so that
// each misbehaviour is the only difference. `runScripted` drives a HostSession against it.

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <vector>

#include "host/host_loop.h"
#include "host/host_session.h"
#include "link/frame.h"
#include "link/messages.h"

namespace trajlab {

// What the scripted controller does (every field true or as given: a controller that works).
struct ControllerScript {
  bool givesCredit = true;  // ACK and STATUS report the free buffer (false: 0, always)
  bool runs = true;         // START makes it Running (false: it stays Configured)
  bool executes = true;     // while Running, one entry a timer period (false: none)
  bool ends = true;         // the last entry executed: Stopped (false: Running on)
  bool heedsStop = true;    // STOP: at rest, Stopped (false: acknowledged, ignored)
  bool heedsEstop = true;   // ESTOP: at rest, Faulted (false: answered with STATUS, ignored)
};

class ScriptedController {
 public:
  ScriptedController(const Hello& hello, const ControllerScript& script)
      : hello_(hello), script_(script) {}

  // The answers to `frame` from the host at `nowMs` [ms].
  std::vector<Frame> receive(const Frame& frame, std::int64_t nowMs) {
    std::vector<Frame> out;
    const auto ack = [&] {
      lastAccepted_ = frame.sequence;
      out.push_back({MessageType::Ack, own_++, encodePayload(Ack{frame.sequence, credit()})});
    };
    switch (frame.type) {
      case MessageType::Config: {
        seenConfig_ = true;
        const Config config = decodeConfig(frame.payload);
        runLength_ = config.runLength;
        for (std::size_t i = 0; i < kAxes; ++i) pulses_[i] = config.axes[i].startPulses;
        entries_.clear();
        executed_ = 0;
        state_ = ControllerState::Configured;
        ack();
        break;
      }
      case MessageType::Ticks: {
        const Ticks ticks = decodeTicks(frame.payload);
        entries_.insert(entries_.end(), ticks.pulses.begin(), ticks.pulses.end());
        ack();
        break;
      }
      case MessageType::Start:
        seenStart_ = true;
        ack();
        if (script_.runs) change(ControllerState::Running, nowMs, out);
        break;
      case MessageType::Stop:
        ack();
        seenStop_ = true;
        if (script_.heedsStop) change(ControllerState::Stopped, nowMs, out);
        break;
      case MessageType::Estop:
        seenEstop_ = true;
        if (script_.heedsEstop) {
          faults_ |= kFaultEstop;
          change(ControllerState::Faulted, nowMs, out);
        } else {
          out.push_back(status());
        }
        break;
      default:
        // HEARTBEAT: the link is alive; before a session, the host is told who is there.
        if (state_ == ControllerState::Idle)
          out.push_back({MessageType::Hello, own_++, encodePayload(hello_)});
        break;
    }
    return out;
  }

  // Time passes to `nowMs` [ms]: entries executed while Running, STATUS every 100 ms.
  std::vector<Frame> advance(std::int64_t nowMs) {
    std::vector<Frame> out;
    if (state_ == ControllerState::Running && script_.executes) {
      const auto due =
          static_cast<std::uint32_t>((nowMs - runningSinceMs_) * 1000 / hello_.timerPeriodUs);
      const auto buffered = static_cast<std::uint32_t>(entries_.size());
      for (; executed_ < std::min({due, buffered, runLength_}); ++executed_)
        for (std::size_t i = 0; i < kAxes; ++i) pulses_[i] += entries_[executed_][i];
      if (executed_ == runLength_ && script_.ends) change(ControllerState::Stopped, nowMs, out);
    }
    if (state_ != ControllerState::Idle && nowMs >= nextStatusMs_) {
      out.push_back(status());
      nextStatusMs_ = nowMs + 100;
    }
    return out;
  }

  // Whether CONFIG, START, STOP and ESTOP came (read from any thread).
  bool seenConfig() const { return seenConfig_; }
  bool seenStart() const { return seenStart_; }
  bool seenStop() const { return seenStop_; }
  bool seenEstop() const { return seenEstop_; }

 private:
  std::uint32_t credit() const { return script_.givesCredit ? hello_.bufferCapacity - fill() : 0; }
  std::uint32_t fill() const { return static_cast<std::uint32_t>(entries_.size()) - executed_; }
  Frame status() {
    Status s;
    s.state = state_;
    s.faults = faults_;
    s.lastAccepted = lastAccepted_;
    s.executedTicks = executed_;
    s.bufferFill = fill();
    s.bufferFree = credit();
    s.pulses = pulses_;
    return {MessageType::Status, own_++, encodePayload(s)};
  }
  void change(ControllerState state, std::int64_t nowMs, std::vector<Frame>& out) {
    if (state == ControllerState::Running) runningSinceMs_ = nowMs;
    state_ = state;
    out.push_back(status());
  }

  Hello hello_;
  ControllerScript script_;
  ControllerState state_ = ControllerState::Idle;
  std::uint16_t own_ = 0, lastAccepted_ = 0, faults_ = 0;
  std::uint32_t runLength_ = 0, executed_ = 0;
  std::vector<std::array<std::int16_t, kAxes>> entries_;  // every entry received, in run order
  std::array<std::int32_t, kAxes> pulses_{};              // the encoder counts [pulses]
  std::int64_t runningSinceMs_ = 0, nextStatusMs_ = 0;
  std::atomic<bool> seenConfig_{false}, seenStart_{false}, seenStop_{false}, seenEstop_{false};
};

// What the host's session did against the scripted controller, on a clock moved 10 ms a step.
struct ScriptedRun {
  StreamReport report;
  std::int64_t endedMs = 0;  // when the session ended [ms after its start]
};

// Streams `job` to a controller of `hello` playing `script`, with `options`; `stopAtMs`,
// `estopAtMs` [ms]: when the user asks for STOP and ESTOP (negative: never). Gives up (report
// "still running") after `limitMs` [ms].
inline ScriptedRun runScripted(const StreamJob& job, const Hello& hello,
                               const ControllerScript& script, const HostOptions& options = {},
                               std::int64_t stopAtMs = -1, std::int64_t estopAtMs = -1,
                               std::int64_t limitMs = 3'600'000) {
  ScriptedController controller(hello, script);
  HostSession session(job, hello, options, 0);
  std::int64_t now = 0;
  for (; !session.finished() && now <= limitMs; now += 10) {
    if (now == stopAtMs) session.requestStop();
    if (now == estopAtMs) session.requestEstop();
    for (const Frame& frame : session.poll(now))
      for (const Frame& answer : controller.receive(frame, now)) session.receive(answer, now);
    for (const Frame& answer : controller.advance(now)) session.receive(answer, now);
  }
  ScriptedRun run{session.report(), now - 10};
  if (!session.finished()) run.report.error = "still running";
  return run;
}

// Serves `controller` on `link` on the steady clock until `stop` or the host leaves.
inline void serveScripted(ByteLink& link, ScriptedController& controller,
                          const std::atomic<bool>& stop) {
  FrameLink frames(link);
  const auto start = std::chrono::steady_clock::now();
  const auto nowMs = [&] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() -
                                                                 start)
        .count();
  };
  try {
    while (!stop) {
      for (const Frame& frame : frames.receive(2)) frames.send(controller.receive(frame, nowMs()));
      frames.send(controller.advance(nowMs()));
    }
  } catch (const LinkClosed&) {
  }
}

}  // namespace trajlab
