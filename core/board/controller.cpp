#include "board/controller.h"

#include "board/wire.h"

namespace trajlab {
namespace board {

namespace {

// Whether a host message type is sequenced (the message table).
bool sequenced(uint8_t type) {
#define TRAJLAB_BOARD_SEQUENCED(enumerator, byte, name, direction, isSequenced, ...) \
  if (type == byte) return isSequenced;
  TRAJLAB_WIRE_MESSAGES(TRAJLAB_BOARD_SEQUENCED)
#undef TRAJLAB_BOARD_SEQUENCED
  return false;
}

// A number within the 32 768 before the expected one: a resend whose ACK was lost.
bool duplicate(uint16_t sequence, uint16_t expected) {
  const uint16_t behind = static_cast<uint16_t>(expected - sequence);
  return behind >= 1 && behind <= 32768;
}

}  // namespace

// --- Answers ---

void Controller::send(Type type, uint16_t payloadSize) {
  const uint16_t size = sealFrame(out_, type, ownSequence_++, payloadSize);
  write_(context_, out_, size);
}

void Controller::sendHello() {
  writeHello(out_ + kHeaderSize);
  send(Type::Hello, kHelloSize);
}

void Controller::sendStatus() {
  const Motion::Snapshot s = motion_.snapshot();
  const uint16_t fill = motion_.ring().fill();
  StatusFields status;
  status.state = state_;
  status.faults = s.faults;
  status.lastSequence = lastSequence_;
  status.lastAccepted = lastAccepted_;
  status.executedTicks = s.executed;
  status.bufferFill = fill;
  status.bufferFree = static_cast<uint16_t>(kBufferCapacity - fill);
  for (uint8_t i = 0; i < kAxes; ++i) status.pulses[i] = s.counts[i];
  writeStatus(out_ + kHeaderSize, status);
  send(Type::Status, kStatusSize);
}

void Controller::ack(uint16_t sequence) {
  writeAck(out_ + kHeaderSize, sequence, credit());
  send(Type::Ack, kAckSize);
}

void Controller::nak(NakReason reason) {
  ++counts_.naks;
  writeNak(out_ + kHeaderSize, expected_, reason, credit());
  send(Type::Nak, kNakSize);
}

// --- The link ---

void Controller::linkUp(uint32_t nowMs) {
  nextReportMs_ = nowMs + kReportPeriodMs;
  lastFrameMs_ = nowMs;
  sendHello();
}

void Controller::receive(const uint8_t* bytes, uint16_t size, uint32_t nowMs) {
  for (uint16_t i = 0; i < size; ++i) {
    receiver_.push(bytes[i], nowMs);
    if (!receiver_.eventsDue()) continue;
    for (FrameEvent event = receiver_.next(); event != FrameEvent::None; event = receiver_.next()) {
      if (event == FrameEvent::Frame) {
        onFrame(nowMs);
      } else {
        // Never answered: the sender's timeout resends.
        ++counts_.rejections;
      }
    }
  }
}

void Controller::onFrame(uint32_t nowMs) {
  ++counts_.framesReceived;
  lastFrameMs_ = nowMs;
  follow();
  const uint8_t type = receiver_.type();
  // ESTOP is acted on at once, whatever its number and the state.
  if (type == static_cast<uint8_t>(Type::Estop)) return onEstop();
  if (type == static_cast<uint8_t>(Type::Heartbeat)) {
    // A host outside a session asks who the board is.
    if (state_ == State::Idle || state_ == State::Stopped || state_ == State::Faulted) sendHello();
    return;
  }
  // The board's own messages from the host are no message for it: ignored.
  if (sequenced(type)) onSequenced();
}

void Controller::onSequenced() {
  const uint16_t sequence = receiver_.sequence();
  // A CONFIG opens a session at its own number, unless it repeats the one that opened this one.
  if (receiver_.type() == static_cast<uint8_t>(Type::Config)) {
    if (!isConfigResend()) return onConfig();
    ++counts_.duplicates;
    return ack(sequence);
  }
  if (state_ == State::Idle) return nak(NakReason::WrongState);
  if (sequence == expected_) {
    const NakReason refusal = execute();
    if (refusal != NakReason::None) return nak(refusal);
    lastAccepted_ = sequence;
    ++expected_;
    return ack(sequence);
  }
  if (duplicate(sequence, expected_)) {
    ++counts_.duplicates;
    return ack(sequence);
  }
  nak(NakReason::OutOfSequence);
}

bool Controller::isConfigResend() const {
  const uint16_t sequence = receiver_.sequence();
  if (state_ != State::Configured || sequence != lastAccepted_ ||
      expected_ != static_cast<uint16_t>(sequence + 1))
    return false;
  const uint8_t* payload = receiver_.payload();
  for (uint8_t i = 0; i < kConfigSize; ++i)
    if (payload[i] != configPayload_[i]) return false;
  return true;
}

void Controller::onConfig() {
  const uint16_t sequence = receiver_.sequence();
  // A refused CONFIG changes nothing: the NAK names the number expected so far.
  if (state_ == State::Running || state_ == State::Stopping) return nak(NakReason::WrongState);
  BoardConfig config;
  const NakReason refusal = decodeConfig(receiver_.payload(), config);
  if (refusal != NakReason::None) return nak(refusal);
  // A new session: counters, faults and the buffer reset, each axis at its start count.
  config_ = config;
  const uint8_t* payload = receiver_.payload();
  for (uint8_t i = 0; i < kConfigSize; ++i) configPayload_[i] = payload[i];
  motion_.configure(config.axes, config.runLength);
  expected_ = static_cast<uint16_t>(sequence + 1);
  lastAccepted_ = lastSequence_ = sequence;
  nextEntry_ = 0;
  pendingFirst_ = pendingCount_ = 0;
  ack(sequence);
  // A session again in Configured still reports its new start.
  if (state_ == State::Configured) return sendStatus();
  setState(State::Configured);
}

NakReason Controller::execute() {
  switch (static_cast<Type>(receiver_.type())) {
    case Type::Ticks:
      return onTicks();
    case Type::Knots:
      return NakReason::WrongMode;
    case Type::Start:
      return onStart();
    case Type::Stop:
      onStop();
      return NakReason::None;
    default:
      return NakReason::BadPayload;
  }
}

NakReason Controller::onTicks() {
  uint32_t first = 0;
  uint16_t count = 0;
  if (!decodeTicksHeader(receiver_.payload(), receiver_.payloadSize(), first, count))
    return NakReason::BadPayload;
  if (state_ != State::Configured && state_ != State::Running && state_ != State::Faulted)
    return NakReason::WrongState;
  if (first != nextEntry_ || first + count > config_.runLength) return NakReason::BadPayload;
  if (count > credit()) return NakReason::NoCredit;
  const uint8_t* entry = receiver_.payload() + kTicksHeaderSize;
  TickRing& ring = motion_.ring();
  for (uint16_t k = 0; k < count; ++k, entry += kTickEntrySize)
    ring.push(loadI16(entry), loadI16(entry + 2));
  nextEntry_ += count;
  // Its record, or the newest record extended to it when the records are full.
  const uint16_t sequence = receiver_.sequence();
  if (pendingCount_ == kPendingRecords) {
    Pending& newest = pending_[(pendingFirst_ + pendingCount_ - 1) % kPendingRecords];
    newest.sequence = sequence;
    newest.end = nextEntry_;
  } else {
    pending_[(pendingFirst_ + pendingCount_++) % kPendingRecords] = {sequence, nextEntry_};
  }
  return NakReason::None;
}

NakReason Controller::onStart() {
  if (motion_.estopPressed()) return NakReason::WrongState;
  if (state_ != State::Configured && state_ != State::Faulted) return NakReason::WrongState;
  linkLossRaised_ = false;
  motion_.start();
  setState(State::Running);
  return NakReason::None;
}

void Controller::onStop() {
  // Running ramps down (its ramp discards the buffer); otherwise the buffer is discarded at once,
  // and Configured is Stopped.
  if (state_ == State::Running) return motion_.requestStop(0);
  if (state_ == State::Stopping) return;
  motion_.clearRing();
  nextEntry_ = motion_.executed();
  pendingFirst_ = pendingCount_ = 0;
  if (state_ == State::Configured) setState(State::Stopped);
}

void Controller::onEstop() {
  if (state_ == State::Running || state_ == State::Stopping) {
    motion_.requestStop(kFaultEstop);
  } else if (state_ != State::Idle) {
    motion_.requestStop(kFaultEstop);
    motion_.clearRing();
    nextEntry_ = motion_.executed();
    setState(State::Faulted);
  }
  sendStatus();
}

// --- State ---

void Controller::setState(State state) {
  if (state == state_) return;
  state_ = state;
  sendStatus();
}

void Controller::markExecuted(uint32_t executed) {
  while (pendingCount_ > 0 && pending_[pendingFirst_].end <= executed) {
    lastSequence_ = pending_[pendingFirst_].sequence;
    pendingFirst_ = static_cast<uint8_t>((pendingFirst_ + 1) % kPendingRecords);
    --pendingCount_;
  }
}

void Controller::follow() {
  // The phase before how it ended: the interrupt sets the one before the other.
  const Motion::Phase phase = motion_.phase();
  const bool faulted = motion_.faulted();
  const uint32_t executed = motion_.executed();
  markExecuted(executed);
  if (state_ == State::Running && phase == Motion::kStopping) setState(State::Stopping);
  if ((state_ == State::Running || state_ == State::Stopping) && phase == Motion::kRest) {
    if (faulted) {
      // Whatever was buffered is gone; a resumed run continues at the first entry not executed.
      motion_.clearRing();
      nextEntry_ = executed;
      pendingFirst_ = pendingCount_ = 0;
      setState(State::Faulted);
    } else {
      setState(State::Stopped);
    }
  }
  // The E-stop input before START: the configured run is over.
  if (state_ == State::Configured && motion_.estopPressed()) {
    motion_.requestStop(kFaultEstop);
    motion_.clearRing();
    setState(State::Faulted);
  }
}

void Controller::poll(uint32_t nowMs) {
  follow();
  // The link timeout while running.
  if (state_ == State::Running && !linkLossRaised_ && config_.linkTimeoutMs > 0 &&
      nowMs - lastFrameMs_ > config_.linkTimeoutMs) {
    linkLossRaised_ = true;
    motion_.requestStop(kFaultLinkLoss);
  }
  // The reports every 100 ms. (The spec's STATUS as soon as half the buffer has drained since the
  // credit was last reported needs nothing more: at one entry a period the 100 ms STATUS always
  // comes first.)
  static_assert(kBufferCapacity / 2 * kTimerPeriodUs / 1000 > kReportPeriodMs,
                "half the buffer drains within a report period: STATUS on the half-buffer rule");
  if (static_cast<int32_t>(nowMs - nextReportMs_) < 0) return;
  nextReportMs_ += kReportPeriodMs;
  if (static_cast<int32_t>(nowMs - nextReportMs_) >= 0) nextReportMs_ = nowMs + kReportPeriodMs;
  if (state_ != State::Idle) return sendStatus();
  writeHeartbeat(out_ + kHeaderSize, nowMs);
  send(Type::Heartbeat, kHeartbeatSize);
}

}  // namespace board
}  // namespace trajlab
