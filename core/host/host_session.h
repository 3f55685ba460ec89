#pragma once
// The host's side of a session, as a state machine with no clock and no I/O of its own (the link
// driver, host_loop.h, feeds it what arrives and the time, and sends what it gives): CONFIG, then
// the entries in frames within the controller's credit and at most `window` unacknowledged, START
// once the look-ahead is buffered, resends on NAK or timeout (go-back-N), and the end: the
// controller at rest with the expected encoder counts (ok), or a safe stop with its faults. Each
// phase has a deadline (session_deadlines.h): a controller that answers but does not progress
// ends the session with the phase named.

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "host/host_options.h"
#include "host/session_deadlines.h"
#include "host/stream_job.h"
#include "link/frame.h"
#include "link/messages.h"

namespace trajlab {

// What a stream did: the report `stream --json` prints.
struct StreamReport {
  bool ok = false;                                     // ended at rest at the expected counts
  StreamMode mode = StreamMode::Ticks;                 // ticks or knots
  std::array<std::int64_t, kAxes> expectedPulses{};    // [pulses]
  std::array<std::int64_t, kAxes> controllerPulses{};  // the controller's last STATUS [pulses]
  long framesSent = 0;                                 // frames, resends included
  long bytesSent = 0;                                  // [bytes]
  long resends = 0;                                    // frames sent again
  long naks = 0;                                       // NAKs received
  long underruns = 0;                                  // Underrun faults
  std::vector<std::string> faults;                     // "Underrun", "LinkLoss", …
  std::string error;                                   // why it did not end ok ("" when ok)
  double durationS = 0;                                // first frame to the end [s]
};

// What a progress line or a gauge shows.
struct StreamProgress {
  ControllerState state = ControllerState::Idle;  // the controller's, from its last STATUS
  std::size_t entriesSent = 0;                    // entries sent at least once
  std::size_t entries = 0;                        // entries of the run
  std::size_t ticksAccepted = 0;                  // periods the acknowledged entries settle
  std::uint32_t executedTicks = 0;                // periods the controller executed
  std::size_t ticks = 0;                          // periods of the run
  std::uint32_t bufferFill = 0;                   // [entries]
  std::uint32_t bufferCapacity = 0;               // [entries]
  std::array<std::int32_t, kAxes> pulses{};       // the controller's encoder counts [pulses]
  long resends = 0;                               // frames sent again
};

// Where a session's run is. Each step happens once, in this order, except that a NAK naming START
// sends it again (Running back to Filling); any phase may end (Finished).
enum class SessionPhase {
  Configuring,  // CONFIG sent, until it is acknowledged
  Filling,      // entries sent within the credit until the look-ahead is buffered
  Running,      // START queued: entries sent as the controller executes
  Finishing,    // every entry and START accepted: the final STATUS awaited
  Finished,     // ended: the report says how
};

// What the user asked to stop, and how far the host got with it (apart from the run's phase: a
// stop may come in any of them). An ESTOP supersedes a STOP; nothing goes back to None.
enum class StopPhase {
  None,           // no stop asked
  StopAsked,      // STOP to send (once configured), or to send again after a NAK named it
  StopSent,       // STOP queued
  EstopAsked,     // ESTOP to send at the next poll
  EstopSent,      // ESTOP sent, sent again every resend timeout until a STATUS answers it
  EstopAnswered,  // a STATUS showed the controller stopping
};

class HostSession {
 public:
  // A session streaming `job` to the controller `hello`; `nowMs` [ms] is the driver's clock.
  HostSession(StreamJob job, const Hello& hello, HostOptions options, std::int64_t nowMs);

  // A good frame from the controller.
  void receive(const Frame& frame, std::int64_t nowMs);
  // The frames to send now: new ones within credit and window, resends, START, heartbeats.
  std::vector<Frame> poll(std::int64_t nowMs);
  // The link is gone: the session ends with `why`.
  void linkLost(const std::string& why, std::int64_t nowMs);
  // The user stops (STOP: controlled deceleration) or stops at once (ESTOP, sent again every
  // resend timeout until a STATUS shows it acted on).
  void requestStop();
  void requestEstop();
  // The user gives up waiting for the controller (a third stop request): the session ends now,
  // saying where the controller was.
  void abandon(std::int64_t nowMs);

  bool finished() const { return phase_ == SessionPhase::Finished; }
  SessionPhase phase() const { return phase_; }
  StopPhase stopPhase() const { return stop_; }
  const StreamReport& report() const { return report_; }
  StreamProgress progress() const;
  const SessionDeadlines& deadlines() const { return deadlines_; }

 private:
  // A sequenced frame sent and not yet acknowledged.
  struct InFlight {
    Frame frame;
    std::size_t firstEntry;  // the run index of its first entry
    std::size_t entries;     // entries it holds
    std::int64_t sentMs;     // when it last left: sent, after the bytes queued ahead of it [ms]
    int resends;             // times sent again
  };

  // Queues a message of `type` holding `entries` entries: a sequenced one (the message table)
  // with the next number, kept in flight until acknowledged; any other with the last number.
  void send(MessageType type, std::vector<std::uint8_t> payload, std::size_t entries,
            std::int64_t nowMs, std::vector<Frame>& out);
  // Queues `frame` to go out; returns when it will have left the link [ms].
  std::int64_t transmit(const Frame& frame, std::int64_t nowMs, std::vector<Frame>& out);
  // A round trip of `sampleMs` [ms] measured: the resend timeout follows it.
  void measured(double sampleMs);
  // The frames up to and including `sequence` are accepted at `nowMs` [ms] (false when it is not
  // in flight).
  bool acknowledge(std::uint16_t sequence, std::int64_t nowMs);
  // The controller expects `sequence` next: everything from it on is unaccepted and is sent
  // again, rebuilt from its entries (safe: none of it was accepted).
  void rewind(std::uint16_t sequence);
  std::size_t entriesInFlight() const;
  void onNak(const Nak& nak, std::int64_t nowMs);
  void onStatus(const Status& status, std::int64_t nowMs);
  void end(const std::string& error, std::int64_t nowMs);
  Frame dataFrame(std::size_t count);
  // Why the phase the session is in has gone past its deadline by `nowMs` [ms]; none when it has
  // not.
  std::optional<std::string> overdue(std::int64_t nowMs);
  // "the controller reports Running at tick 120 of 3172", or that it sent no STATUS.
  std::string controllerAt() const;

  StreamJob job_;
  Hello hello_;
  HostOptions options_;
  StreamReport report_;
  std::int64_t startMs_;
  std::uint16_t sequence_ = 0;    // the next sequence number
  std::deque<InFlight> unacked_;  // sent, not yet acknowledged, in order
  std::size_t nextEntry_ = 0;     // the run index of the next entry to put in a frame
  std::uint32_t credit_ = 0;      // free entries after the last acknowledged frame
  std::size_t lookahead_ = 0;     // entries to buffer before START [entries]
  SessionPhase phase_ = SessionPhase::Configuring;
  StopPhase stop_ = StopPhase::None;
  // The number the last NAK rewound to, until it is acknowledged: later NAKs naming it answer
  // frames sent before the rewind and are not acted on again.
  std::optional<std::uint16_t> rewoundTo_;
  std::optional<std::string> refusal_;  // a NAK WrongState, until STATUS explains it
  std::int64_t refusedMs_ = 0;          // when [ms]
  std::int64_t lastSentMs_ = 0;         // the last frame sent [ms]
  double departsMs_ = 0;                // when the bytes queued so far will have left [ms]
  double srttMs_ = -1, rttvarMs_ = 0;   // smoothed round trip and its variation [ms]; -1: none
  double timeoutMs_ = 0;                // the resend timeout now [ms]
  std::int64_t lastHeardMs_ = 0;        // the last frame from the controller [ms]
  std::optional<Status> status_;        // the controller's last STATUS

  // The phases' deadlines and when each phase last progressed.
  SessionDeadlines deadlines_;
  // Configuring, filling and running: since the session began, CONFIG's ACK, the last entry
  // accepted before START, START, or the last period executed [ms].
  std::int64_t progressMs_ = 0;
  std::optional<std::int64_t> stoppingSinceMs_;  // STOP or ESTOP sent, or a safe stop seen [ms]
  std::int64_t finishingSinceMs_ = 0;            // when Finishing began [ms]
  std::int64_t finishMs_ = 0;                    // the finishing deadline then [ms]
  std::int64_t estopSentMs_ = 0;                 // ESTOP's last sending [ms]
};

}  // namespace trajlab
