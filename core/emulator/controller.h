#pragma once
// The emulated dual-CPU pulse controller (paper section 4.1), as a state machine with no clock
// and no I/O of its own: the link driver (controller_loop.h) hands it the frames that arrive,
// calls the timer interrupt once per period and the status timer every 100 ms, and sends the
// frames it queues. It follows resources/protocol/trajlab-controller-protocol.md: sequence
// numbers and duplicates, credit, the states, safe stops with bounded deceleration and the fault
// bits. In tick mode the host's TICKS fill the shared ring buffer the timer interrupt reads; in
// knot mode KNOTS go through CPU #1 and CPU #2 (trajectory_task.h) first.

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "emulator/pulse_generator.h"
#include "emulator/ring_buffer.h"
#include "emulator/trajectory_task.h"
#include "host/tick_stream.h"
#include "link/frame.h"
#include "link/messages.h"

namespace trajlab {

// What the controller counted, for the totals it prints on exit.
struct ControllerTotals {
  long framesReceived = 0;      // good frames from the host
  long framesRejected = 0;      // malformed bytes rejected (never answered)
  long duplicates = 0;          // sequenced frames seen again (ACKed, not executed)
  long naks = 0;                // NAKs sent
  long faults = 0;              // faults raised (safe stops)
  long ticksExecuted = 0;       // timer periods that executed an entry, over all sessions
  std::uint16_t faultBits = 0;  // every fault bit raised, over all sessions
};

// The hardware trajlab-ctl-sim emulates unless told otherwise: a 1 ms timer (MC6840), a
// 4096-entry buffer, and per axis an encoder of 1000 lines read in quadrature through a 50:1
// gear (200 000 pulses a turn, 31 831 pulses/rad), a PCL-240K's 240 000 pulses/s, and a ramp of
// 3.2·10⁷ pulses/s² (about 1000 rad/s²: the velocity steps of linear interpolation at the
// paper's speeds, 0.56 rad/s within one period, stay within it).
Hello emulatedHardware();

class ControllerEmulator {
 public:
  // A controller of hardware `hello` (timer period, buffer capacity, axes), idle. `log` receives
  // one line per state change and per refusal ("state Configured -> Running at tick 0").
  explicit ControllerEmulator(const Hello& hello, std::function<void(const std::string&)> log = {});

  const Hello& hello() const { return hello_; }

  // A host connected: HELLO is queued.
  void linkUp();
  // A good frame from the host: acted on at once, answers queued.
  void receive(const Frame& frame);
  // Bytes the decoder rejected: counted and logged, never answered.
  void rejected(const MalformedFrame& malformed);
  // The link is gone or silent beyond the session's timeout (`why`): a safe stop if moving.
  void linkLost(const std::string& why);

  // One timer period: executes the next entry while Running, ramps down while Stopping.
  void timerInterrupt();
  // The 100 ms timer: STATUS while a session is open, HEARTBEAT when idle.
  void statusTimer();

  // Whether the timer interrupt has work (Running or Stopping).
  bool moving() const;
  // Running, and the next period's entry is not there yet (an underrun unless it comes in time).
  bool starved() const;
  // The session's link timeout [ms]; 0 when no session is open or it has none.
  std::uint32_t linkTimeoutMs() const;

  ControllerState state() const { return state_; }
  Status status() const;
  const ControllerTotals& totals() const { return totals_; }

  // The frames queued for the host, in order; the queue is emptied.
  std::vector<Frame> takeOutput();

  // Whether to record every period's pulses (entries and safe-stop ramps alike) from the next
  // CONFIG on, up to limits::kMaxStreamedSamples periods (off by default).
  void recordPeriods(bool on) { recording_ = on; }
  // The periods recorded since the last CONFIG, as a tick stream from the session's start counts
  // (what the pulse generators emitted: the simulated arm's set-points).
  TickStream recordedPeriods() const;

 private:
  // Answers.
  void send(MessageType type, std::vector<std::uint8_t> payload);
  void ack(std::uint16_t sequence);
  void nak(NakReason reason, const std::string& why);
  void sendStatus();

  // Frames.
  void onSequenced(const Frame& frame);
  // The CONFIG that opened this session again (its ACK was lost), nothing accepted since.
  bool isConfigResend(const Frame& frame) const;
  void onConfig(const Frame& frame);
  // Executes a sequenced frame at the expected number; the NAK reason when refused.
  std::optional<NakReason> execute(const Frame& frame, std::string& why);
  std::optional<NakReason> onTicks(const Ticks& ticks, std::uint16_t sequence, std::string& why);
  std::optional<NakReason> onKnots(const Knots& knots, std::uint16_t sequence, std::string& why);
  std::optional<NakReason> onStart(std::string& why);
  void onStop();
  void onEstop();

  // Execution.
  void runPeriod();
  // The period's entry, executed; false when a fault came instead.
  bool executeEntry();
  const TickPulses* nextEntry();
  void popEntry();
  bool runComplete() const;
  void finishRun();
  void fault(std::uint16_t bit, const std::string& why);
  void setState(ControllerState state, const std::string& why);
  void markExecuted();

  std::uint32_t credit() const;
  std::uint32_t bufferFill() const;

  Hello hello_;
  std::function<void(const std::string&)> log_;
  ControllerState state_ = ControllerState::Idle;
  ControllerTotals totals_;
  static constexpr long kLoggedRejections = 20;  // rejections logged per link, then counted
  long rejectedOnLink_ = 0;                      // rejections since the link came up
  std::vector<Frame> output_;
  std::uint16_t ownSequence_ = 0;  // the controller's frame counter

  // The session (from CONFIG on).
  std::optional<Config> config_;
  std::uint16_t expected_ = 0;       // the next sequence number accepted
  std::uint16_t lastAccepted_ = 0;   // the last sequenced frame accepted
  std::uint16_t lastSequence_ = 0;   // the last frame whose entries are all executed
  std::uint16_t faults_ = 0;         // fault bits since CONFIG or START
  std::uint32_t executedTicks_ = 0;  // periods executed since CONFIG
  std::uint32_t nextEntry_ = 0;      // the run index the next data frame must start at
  ControllerState stopTarget_ = ControllerState::Stopped;  // where a ramp-down ends
  std::array<std::optional<PulseGenerator>, kAxes> axes_;
  std::optional<RingBuffer<TickPulses>> tickRing_;  // tick mode: host → timer interrupt
  std::optional<TrajectoryTask> trajectory_;        // knot mode: CPU #1 and CPU #2
  // Data frames not yet executed whole: their sequence and the progress that completes them
  // (tick mode: the run index after their last tick; knot mode: their last knot's time [s]).
  struct Pending {
    std::uint16_t sequence;
    double doneAt;
  };
  std::deque<Pending> pending_;
  std::uint32_t reportedCredit_ = 0;  // the credit the host was last told
  bool recording_ = false;
  std::vector<std::array<std::int16_t, kAxes>> recorded_;  // pulses of each period since CONFIG
};

}  // namespace trajlab
