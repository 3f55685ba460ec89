#pragma once
// The board's main loop side (the paper's CPU #1): the controller protocol's state machine in tick
// mode (resources/protocol/trajlab-controller-protocol.md). It takes the received bytes with
// their time, answers frames (sequence numbers, duplicates, credit, NAKs), fills the tick ring
// the timer interrupt's Motion empties, and reports: HELLO when the link comes up and to a
// HEARTBEAT outside a run, STATUS every 100 ms in a session (before half the buffer can drain: the
// spec's half-buffer STATUS), on every state change and in answer to ESTOP, HEARTBEAT every 100 ms
// in Idle. It starts safe stops (STOP, ESTOP, the link timeout while Running, the E-stop
// input while Configured) and follows the ones Motion starts itself (underrun, axis limit, the
// E-stop input while moving). A knot-mode CONFIG is answered NAK WrongMode (ticks only). No clock
// and no I/O of its own: the caller passes the time and a function that writes bytes out.

#include <stdint.h>

#include "board/board_messages.h"
#include "board/frame_receiver.h"
#include "board/motion.h"

namespace trajlab {
namespace board {

// Writes `size` bytes to the host (blocking until they are queued).
typedef void (*WriteBytes)(void* context, const uint8_t* bytes, uint16_t size);

constexpr uint32_t kReportPeriodMs = 100;  // STATUS in a session, HEARTBEAT in Idle [ms]

// What the controller counted (for the tests and a debugger).
struct ControllerCounts {
  uint16_t framesReceived = 0;  // good frames
  uint16_t rejections = 0;      // malformed bytes rejected (garbage runs, bad headers, CRCs)
  uint16_t duplicates = 0;      // sequenced frames seen again
  uint16_t naks = 0;            // NAKs sent
};

class Controller {
 public:
  Controller(WriteBytes write, void* context) : write_(write), context_(context) {}

  // The timer interrupt's side.
  Motion& motion() { return motion_; }

  // The link is up (reset): HELLO, the report clock starts at `nowMs`.
  void linkUp(uint32_t nowMs);
  // `size` bytes from the host at `nowMs` [ms]: frames they complete are acted on at once.
  void receive(const uint8_t* bytes, uint16_t size, uint32_t nowMs);
  // The main loop's turn at `nowMs`: follows Motion, the reports, the link timeout.
  void poll(uint32_t nowMs);

  State state() const { return state_; }
  // Whether the step drivers are enabled: while a run is configured (Configured, Running,
  // Stopping).
  bool driversEnabled() const {
    return state_ == State::Configured || state_ == State::Running || state_ == State::Stopping;
  }
  const ControllerCounts& counts() const { return counts_; }

 private:
  // Answers.
  void send(Type type, uint16_t payloadSize);
  void sendHello();
  void sendStatus();
  void ack(uint16_t sequence);
  void nak(NakReason reason);

  // Frames.
  void onFrame(uint32_t nowMs);
  void onSequenced();
  bool isConfigResend() const;
  void onConfig();
  NakReason execute();
  NakReason onTicks();
  NakReason onStart();
  void onStop();
  void onEstop();

  // State.
  void follow();
  void setState(State state);
  void markExecuted(uint32_t executed);
  uint16_t credit() const { return motion_.ring().free(); }

  WriteBytes write_;
  void* context_;
  FrameReceiver receiver_;
  Motion motion_;
  uint8_t out_[kMaxSentFrame];  // the frame being sent
  uint16_t ownSequence_ = 0;    // the board's frame counter
  State state_ = State::Idle;
  ControllerCounts counts_;

  // The clocks [ms].
  uint32_t nextReportMs_ = 0;
  uint32_t lastFrameMs_ = 0;

  // The session (from CONFIG on).
  BoardConfig config_;
  uint8_t configPayload_[kConfigSize];  // the CONFIG that opened it, to know its resend
  uint16_t expected_ = 0;               // the next sequence number accepted
  uint16_t lastAccepted_ = 0;           // the last sequenced frame accepted
  uint16_t lastSequence_ = 0;           // the last frame whose entries are all executed
  uint32_t nextEntry_ = 0;              // the run index the next TICKS must start at
  bool linkLossRaised_ = false;         // the link timeout has asked for its stop

  // TICKS frames not yet executed whole: their sequence and the run index after their last
  // entry. When full, the newest record takes over the next frame (lastSequence then skips it).
  struct Pending {
    uint16_t sequence;
    uint32_t end;
  };
  static constexpr uint8_t kPendingRecords = 16;
  Pending pending_[kPendingRecords];
  uint8_t pendingFirst_ = 0;
  uint8_t pendingCount_ = 0;
};

}  // namespace board
}  // namespace trajlab
