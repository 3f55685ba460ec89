#include "emulator/controller.h"

#include <cmath>
#include <utility>

#include "common/error.h"
#include "common/limits.h"
#include "link/message_names.h"
#include "link/method_code.h"

namespace trajlab {

namespace {

// A number within the 32 768 before the expected one: a resend whose ACK was lost.
bool duplicate(std::uint16_t sequence, std::uint16_t expected) {
  const auto behind = static_cast<std::uint16_t>(expected - sequence);
  return behind >= 1 && behind <= 32768;
}

// CONFIG against the hardware: "" or why not.
std::string configProblem(const Config& config, const Hello& hello) {
  for (std::size_t i = 0; i < kAxes; ++i) {
    const std::string axis = "[" + std::to_string(i) + "]";
    if (config.axes[i].maxPulseRate < 1 || config.axes[i].maxPulseRate > hello.axes[i].maxPulseRate)
      return "max_pulse_rate" + axis + " = " + std::to_string(config.axes[i].maxPulseRate) +
             " must be from 1 to the axis's " + std::to_string(hello.axes[i].maxPulseRate) +
             " pulses/s";
    if (config.axes[i].maxPulseAccel < 1 ||
        config.axes[i].maxPulseAccel > hello.axes[i].maxPulseAccel)
      return "max_pulse_accel" + axis + " = " + std::to_string(config.axes[i].maxPulseAccel) +
             " must be from 1 to the axis's " + std::to_string(hello.axes[i].maxPulseAccel) +
             " pulses/s^2";
  }
  if (config.mode == StreamMode::Knots && config.method != 0 && !methodOfCode(config.method))
    return "method = " + std::to_string(config.method) + " is no method code";
  return "";
}

}  // namespace

Hello emulatedHardware() {
  Hello hello;
  hello.timerPeriodUs = 1000;
  hello.bufferCapacity = 4096;
  const AxisInfo axis{200000 / (2 * M_PI), 240000, 32000000};
  hello.axes = {axis, axis};
  hello.modes = kModesAll;
  hello.name = "trajlab-ctl-sim";
  return hello;
}

ControllerEmulator::ControllerEmulator(const Hello& hello,
                                       std::function<void(const std::string&)> log)
    : hello_(hello), log_(std::move(log)) {}

// --- Answers ---

void ControllerEmulator::send(MessageType type, std::vector<std::uint8_t> payload) {
  output_.push_back({type, ownSequence_++, std::move(payload)});
}

void ControllerEmulator::ack(std::uint16_t sequence) {
  reportedCredit_ = credit();
  send(MessageType::Ack, encodePayload(Ack{sequence, reportedCredit_}));
}

void ControllerEmulator::nak(NakReason reason, const std::string& why) {
  ++totals_.naks;
  if (log_) log_("NAK " + why);
  reportedCredit_ = credit();
  send(MessageType::Nak, encodePayload(Nak{expected_, reason, reportedCredit_}));
}

void ControllerEmulator::sendStatus() {
  reportedCredit_ = credit();
  send(MessageType::Status, encodePayload(status()));
}

Status ControllerEmulator::status() const {
  Status s;
  s.state = state_;
  s.faults = faults_;
  s.lastSequence = lastSequence_;
  s.lastAccepted = lastAccepted_;
  s.executedTicks = executedTicks_;
  s.bufferFill = bufferFill();
  s.bufferFree = credit();
  for (std::size_t i = 0; i < kAxes; ++i)
    s.pulses[i] = axes_[i] ? static_cast<std::int32_t>(axes_[i]->counter()) : 0;
  return s;
}

std::vector<Frame> ControllerEmulator::takeOutput() {
  return std::exchange(output_, {});
}

// --- The link ---

void ControllerEmulator::linkUp() {
  if (log_) log_("host connected");
  rejectedOnLink_ = 0;
  send(MessageType::Hello, encodePayload(hello_));
}

void ControllerEmulator::rejected(const MalformedFrame& malformed) {
  ++totals_.framesRejected;
  // The first few of a link are logged, the rest counted (a host sending garbage would else fill
  // the log at the link's rate).
  if (!log_ || ++rejectedOnLink_ > kLoggedRejections + 1) return;
  log_(rejectedOnLink_ <= kLoggedRejections
           ? "rejected " + std::to_string(malformed.bytes) + " bytes: " + malformed.message
           : "rejected more than " + std::to_string(kLoggedRejections) +
                 " times on this link: the rest is counted, not logged");
}

void ControllerEmulator::linkLost(const std::string& why) {
  if (log_ && rejectedOnLink_ > kLoggedRejections)
    log_("rejected " + std::to_string(rejectedOnLink_) + " times on this link");
  if (log_) log_("link lost: " + why);
  if (state_ == ControllerState::Running) fault(kFaultLinkLoss, why);
}

void ControllerEmulator::receive(const Frame& frame) {
  ++totals_.framesReceived;
  // ESTOP is acted on at once, whatever its number and the state.
  if (frame.type == MessageType::Estop) return onEstop();
  if (frame.type == MessageType::Heartbeat) {
    // A host not in a session asks who the controller is (a pty cannot tell hosts apart).
    if (!moving() && state_ != ControllerState::Configured)
      send(MessageType::Hello, encodePayload(hello_));
    return;
  }
  // The rest of a host's messages are sequenced (the message table); a controller's own message
  // from the host is no message for it: ignored, never answered (spec, "Messages").
  if (!describe(frame.type).sequenced) {
    if (log_) log_("ignored " + std::string(messageName(frame.type)) + " from the host");
    return;
  }
  onSequenced(frame);
}

bool ControllerEmulator::isConfigResend(const Frame& frame) const {
  // The host sends CONFIG alone until its ACK comes, and links keep their order: a resend arrives
  // before anything else of its session is accepted.
  if (!config_ || state_ != ControllerState::Configured || frame.sequence != lastAccepted_ ||
      expected_ != static_cast<std::uint16_t>(frame.sequence + 1))
    return false;
  try {
    return decodeConfig(frame.payload) == *config_;
  } catch (const Error&) {
    return false;
  }
}

void ControllerEmulator::onSequenced(const Frame& frame) {
  // A CONFIG opens a session at its own number, whatever the number (a host starts again from
  // any), unless it is a resend of the one that opened this session.
  if (frame.type == MessageType::Config) {
    if (!isConfigResend(frame)) return onConfig(frame);
    ++totals_.duplicates;
    return ack(frame.sequence);
  }
  if (!config_) return nak(NakReason::WrongState, "no session: CONFIG first");
  if (frame.sequence == expected_) {
    std::string why;
    if (const std::optional<NakReason> refusal = execute(frame, why))
      return nak(*refusal, std::string(messageName(frame.type)) + " " +
                               std::to_string(frame.sequence) + ": " + why);
    lastAccepted_ = frame.sequence;
    ++expected_;
    return ack(frame.sequence);
  }
  if (duplicate(frame.sequence, expected_)) {
    ++totals_.duplicates;
    return ack(frame.sequence);
  }
  nak(NakReason::OutOfSequence, std::string(messageName(frame.type)) + " " +
                                    std::to_string(frame.sequence) + " out of sequence, expected " +
                                    std::to_string(expected_));
}

void ControllerEmulator::onConfig(const Frame& frame) {
  // A refused CONFIG changes nothing: the session (if any) goes on, and the NAK names the number
  // it expects.
  const std::string refused = "CONFIG " + std::to_string(frame.sequence) + ": ";
  if (state_ == ControllerState::Running || state_ == ControllerState::Stopping)
    return nak(NakReason::WrongState, refused + "while moving: STOP first");
  Config config;
  std::string problem;
  std::optional<TrajectoryTask> trajectory;
  try {
    config = decodeConfig(frame.payload);
    if (!runsMode(hello_, config.mode))
      return nak(NakReason::WrongMode,
                 refused + (config.mode == StreamMode::Ticks ? "tick" : "knot") +
                     " mode, this controller runs " + modesText(hello_.modes));
    problem = configProblem(config, hello_);
    if (problem.empty() && config.mode == StreamMode::Knots) trajectory.emplace(config, hello_);
  } catch (const Error& e) {
    problem = e.what();
  }
  if (!problem.empty()) return nak(NakReason::BadPayload, refused + problem);
  // A new session: counters, faults and buffers reset, each axis set to its start count (the
  // host's word for where the axes are: the spec's start_pulses).
  const Status before = status();
  if (config_ && log_ &&
      (before.pulses[0] != config.axes[0].startPulses ||
       before.pulses[1] != config.axes[1].startPulses))
    log_("CONFIG sets the counts to (" + std::to_string(config.axes[0].startPulses) + ", " +
         std::to_string(config.axes[1].startPulses) + "), they were (" +
         std::to_string(before.pulses[0]) + ", " + std::to_string(before.pulses[1]) + ")");
  config_ = config;
  trajectory_ = std::move(trajectory);
  if (config.mode == StreamMode::Ticks) {
    tickRing_.emplace(hello_.bufferCapacity);
  } else {
    tickRing_.reset();
  }
  for (std::size_t i = 0; i < kAxes; ++i) {
    const AxisConfig& axis = config.axes[i];
    axes_[i].emplace(axis.startPulses,
                     pulseLimits(axis.maxPulseRate, axis.maxPulseAccel, hello_.timerPeriodUs),
                     axis.maxPulseAccel, hello_.timerPeriodUs);
  }
  expected_ = static_cast<std::uint16_t>(frame.sequence + 1);
  lastAccepted_ = lastSequence_ = frame.sequence;
  faults_ = 0;
  executedTicks_ = nextEntry_ = 0;
  pending_.clear();
  recorded_.clear();
  ack(frame.sequence);
  setState(ControllerState::Configured,
           std::string(config.mode == StreamMode::Ticks ? "tick" : "knot") + " mode, " +
               std::to_string(config.runLength) +
               (config.mode == StreamMode::Ticks ? " ticks" : " knots"));
}

std::optional<NakReason> ControllerEmulator::execute(const Frame& frame, std::string& why) {
  try {
    switch (frame.type) {
      case MessageType::Ticks:
        return onTicks(decodeTicks(frame.payload), frame.sequence, why);
      case MessageType::Knots:
        return onKnots(decodeKnots(frame.payload), frame.sequence, why);
      case MessageType::Start:
        return onStart(why);
      case MessageType::Stop:
        onStop();
        return std::nullopt;
      default:
        break;
    }
  } catch (const Error& e) {
    why = e.what();
    return NakReason::BadPayload;
  }
  why = "not a sequenced message";
  return NakReason::BadPayload;
}

namespace {

// The checks KNOTS and TICKS share: the state, where the entries belong in the run, the room.
std::optional<NakReason> entryProblem(ControllerState state, std::uint32_t first, std::size_t count,
                                      std::uint32_t next, std::uint32_t runLength,
                                      std::uint32_t credit, std::string& why) {
  if (state != ControllerState::Configured && state != ControllerState::Running &&
      state != ControllerState::Faulted) {
    why = std::string("entries while ") + stateName(state);
    return NakReason::WrongState;
  }
  if (first != next) {
    why = "first = " + std::to_string(first) + ", the run continues at " + std::to_string(next);
    return NakReason::BadPayload;
  }
  if (first + count > runLength) {
    why = "entries " + std::to_string(first) + " to " + std::to_string(first + count - 1) +
          " are beyond run_length " + std::to_string(runLength);
    return NakReason::BadPayload;
  }
  if (count > credit) {
    why = std::to_string(count) + " entries, room for " + std::to_string(credit);
    return NakReason::NoCredit;
  }
  return std::nullopt;
}

}  // namespace

std::optional<NakReason> ControllerEmulator::onTicks(const Ticks& ticks, std::uint16_t sequence,
                                                     std::string& why) {
  if (!tickRing_) {
    why = "TICKS in knot mode";
    return NakReason::WrongMode;
  }
  if (auto problem = entryProblem(state_, ticks.firstTick, ticks.pulses.size(), nextEntry_,
                                  config_->runLength, credit(), why))
    return problem;
  for (const auto& pulses : ticks.pulses) tickRing_->push({pulses[0], pulses[1]});
  nextEntry_ += static_cast<std::uint32_t>(ticks.pulses.size());
  pending_.push_back({sequence, static_cast<double>(nextEntry_)});
  return std::nullopt;
}

std::optional<NakReason> ControllerEmulator::onKnots(const Knots& knots, std::uint16_t sequence,
                                                     std::string& why) {
  if (!trajectory_) {
    why = "KNOTS in tick mode";
    return NakReason::WrongMode;
  }
  if (state_ == ControllerState::Faulted) {
    why = "knot mode does not resume after a fault: CONFIG a new run";
    return NakReason::WrongState;
  }
  if (auto problem = entryProblem(state_, knots.firstIndex, knots.knots.size(), nextEntry_,
                                  config_->runLength, credit(), why))
    return problem;
  for (const Knot& knot : knots.knots) {
    try {
      trajectory_->acceptKnot(knot);
    } catch (const Error& e) {
      fault(kFaultPlan, "knot " + std::to_string(nextEntry_) + ": " + e.what());
      return std::nullopt;  // accepted: the fault, not a resend, answers it
    }
    ++nextEntry_;
  }
  pending_.push_back({sequence, knots.knots.back().time});
  try {
    trajectory_->run();
  } catch (const Error& e) {
    fault(kFaultPlan, e.what());
  }
  return std::nullopt;
}

std::optional<NakReason> ControllerEmulator::onStart(std::string& why) {
  if (state_ == ControllerState::Configured) {
    setState(ControllerState::Running, "START");
    return std::nullopt;
  }
  if (state_ == ControllerState::Faulted && tickRing_) {
    faults_ = 0;
    setState(ControllerState::Running, "START: resumed at tick " + std::to_string(executedTicks_));
    return std::nullopt;
  }
  why = std::string("START while ") + stateName(state_);
  return NakReason::WrongState;
}

void ControllerEmulator::onStop() {
  if (tickRing_) tickRing_->clear();
  if (trajectory_) trajectory_->clear();
  stopTarget_ = ControllerState::Stopped;
  if (state_ == ControllerState::Running) return setState(ControllerState::Stopping, "STOP");
  if (state_ == ControllerState::Configured) setState(ControllerState::Stopped, "STOP");
}

void ControllerEmulator::onEstop() {
  if (config_ && state_ != ControllerState::Idle) fault(kFaultEstop, "ESTOP");
  sendStatus();
}

// --- Execution ---

const TickPulses* ControllerEmulator::nextEntry() {
  if (tickRing_) return tickRing_->empty() ? nullptr : &tickRing_->front();
  trajectory_->run();
  return trajectory_->nextTick();
}

void ControllerEmulator::popEntry() {
  if (tickRing_) {
    tickRing_->pop();
  } else {
    trajectory_->popTick();
  }
}

bool ControllerEmulator::runComplete() const {
  return tickRing_ ? executedTicks_ == config_->runLength : trajectory_->complete();
}

void ControllerEmulator::timerInterrupt() {
  const bool moved = moving();
  runPeriod();
  // What the pulse generators emitted, when asked to record it (as a tick stream holds it).
  if (!moved || !recording_) return;
  const std::int64_t a = axes_[0]->lastPulses(), b = axes_[1]->lastPulses();
  if (recorded_.size() >= limits::kMaxStreamedSamples || std::llabs(a) > 32767 ||
      std::llabs(b) > 32767) {
    recording_ = false;
    if (log_)
      log_("recording stopped at tick " + std::to_string(executedTicks_) +
           ": beyond 10^7 periods or 32767 pulses a period");
    return;
  }
  recorded_.push_back({static_cast<std::int16_t>(a), static_cast<std::int16_t>(b)});
}

void ControllerEmulator::runPeriod() {
  // While running, the period executes the next entry; when it cannot (a fault), the period is
  // the first of the ramp down, so the pulse rate never drops at once.
  if (state_ == ControllerState::Running && executeEntry()) return;
  if (state_ != ControllerState::Stopping) return;
  bool rest = true;
  for (auto& axis : axes_) rest = axis->decelerate() && rest;
  if (rest) setState(stopTarget_, "at rest");
}

TickStream ControllerEmulator::recordedPeriods() const {
  TickStream ticks;
  ticks.timerPeriodUs = hello_.timerPeriodUs;
  ticks.pulsesPerRad = {hello_.axes[0].pulsesPerRad, hello_.axes[1].pulsesPerRad};
  if (config_) ticks.startPulses = {config_->axes[0].startPulses, config_->axes[1].startPulses};
  ticks.pulses = recorded_;
  return ticks;
}

bool ControllerEmulator::executeEntry() {
  const TickPulses* entry = nullptr;
  try {
    entry = nextEntry();
  } catch (const Error& e) {
    fault(kFaultPlan, e.what());
    return false;
  }
  if (!entry) {
    if (runComplete()) {
      finishRun();
      return true;
    }
    fault(kFaultUnderrun, "buffer empty at tick " + std::to_string(executedTicks_));
    return false;
  }
  // An entry beyond an axis limit is not executed.
  for (std::size_t i = 0; i < kAxes; ++i) {
    const std::string reason = axes_[i]->limitReason((*entry)[i]);
    if (!reason.empty()) {
      fault(kFaultAxisLimit, "axis " + std::to_string(i) + " at tick " +
                                 std::to_string(executedTicks_) + ": " + reason);
      return false;
    }
  }
  for (std::size_t i = 0; i < kAxes; ++i) axes_[i]->emit((*entry)[i]);
  popEntry();
  ++executedTicks_;
  ++totals_.ticksExecuted;
  markExecuted();
  if (runComplete()) finishRun();
  // The host hears of room as soon as half the buffer has drained since it was last told.
  if (credit() >= reportedCredit_ + hello_.bufferCapacity / 2) sendStatus();
  return true;
}

void ControllerEmulator::markExecuted() {
  const double progress = tickRing_ ? static_cast<double>(executedTicks_)
                                    : executedTicks_ * (hello_.timerPeriodUs * 1e-6) + 1e-9;
  while (!pending_.empty() && pending_.front().doneAt <= progress) {
    lastSequence_ = pending_.front().sequence;
    pending_.pop_front();
  }
}

void ControllerEmulator::finishRun() {
  // The run ends at rest: the last period's pulses must be within one step of none.
  for (std::size_t i = 0; i < kAxes; ++i) {
    const std::string reason = axes_[i]->limitReason(0);
    if (!reason.empty())
      return fault(kFaultAxisLimit,
                   "axis " + std::to_string(i) + " stopping at the end: " + reason);
  }
  for (auto& axis : axes_) axis->emit(0);
  while (!pending_.empty()) {
    lastSequence_ = pending_.front().sequence;
    pending_.pop_front();
  }
  setState(ControllerState::Stopped,
           "run complete after " + std::to_string(executedTicks_) + " ticks");
}

void ControllerEmulator::fault(std::uint16_t bit, const std::string& why) {
  faults_ |= bit;
  totals_.faultBits |= bit;
  ++totals_.faults;
  if (log_) log_("fault " + faultText(bit) + ": " + why);
  // Buffered entries are dropped; each axis ramps down at its own deceleration.
  if (tickRing_) tickRing_->clear();
  if (trajectory_) trajectory_->clear();
  nextEntry_ = executedTicks_;
  pending_.clear();
  stopTarget_ = ControllerState::Faulted;
  setState(ControllerState::Stopping, faultText(bit));
  bool rest = true;
  for (auto& axis : axes_) rest = axis->atRest() && rest;
  if (rest) setState(ControllerState::Faulted, "at rest");
}

void ControllerEmulator::setState(ControllerState state, const std::string& why) {
  if (state == state_) return;
  if (log_)
    log_(std::string("state ") + stateName(state_) + " -> " + stateName(state) + " (" + why +
         ") at tick " + std::to_string(executedTicks_));
  state_ = state;
  sendStatus();
}

void ControllerEmulator::statusTimer() {
  if (state_ == ControllerState::Idle)
    return send(MessageType::Heartbeat, encodePayload(Heartbeat{0}));
  sendStatus();
}

// --- Queries ---

bool ControllerEmulator::moving() const {
  return state_ == ControllerState::Running || state_ == ControllerState::Stopping;
}

bool ControllerEmulator::starved() const {
  if (state_ != ControllerState::Running) return false;
  if (tickRing_) return tickRing_->empty() && executedTicks_ < config_->runLength;
  return !trajectory_->nextTick() && !trajectory_->complete() && trajectory_->knotsBuffered() == 0;
}

std::uint32_t ControllerEmulator::linkTimeoutMs() const {
  return config_ ? config_->linkTimeoutMs : 0;
}

std::uint32_t ControllerEmulator::credit() const {
  if (tickRing_) return static_cast<std::uint32_t>(tickRing_->free());
  if (trajectory_) return static_cast<std::uint32_t>(trajectory_->knotsFree());
  return hello_.bufferCapacity;
}

std::uint32_t ControllerEmulator::bufferFill() const {
  if (tickRing_) return static_cast<std::uint32_t>(tickRing_->size());
  if (trajectory_) return static_cast<std::uint32_t>(trajectory_->knotsBuffered());
  return 0;
}

}  // namespace trajlab
