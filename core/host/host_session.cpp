#include "host/host_session.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "link/message_names.h"

namespace trajlab {

namespace {

constexpr int kSilenceMs = 2000;  // nothing from the controller this long: the link is lost [ms]
constexpr int kRefusalMs = 1000;  // a WrongState refusal STATUS does not explain within this [ms]

std::string countsText(const std::array<std::int64_t, kAxes>& counts) {
  return "[" + std::to_string(counts[0]) + ", " + std::to_string(counts[1]) + "]";
}

// Why a frame of type `type` cannot come from a controller (the message table's directions;
// spec, "Messages"), or nothing when it can.
std::optional<std::string> notAControllersMessage(MessageType type) {
  const auto byte = static_cast<std::uint8_t>(type);
  const MessageDescriptor* message = findMessage(byte);
  if (message && message->direction != MessageDirection::HostToController) return std::nullopt;
  std::string taken;
  for (const MessageDescriptor& row : kMessages)
    if (row.direction != MessageDirection::HostToController)
      taken += (taken.empty() ? "" : ", ") + std::string(row.name);
  const std::string rule = ": a host takes only a controller's messages (" + taken + ")";
  if (!message)
    return "the controller sent a frame of type " + typeByteText(byte) +
           ", no message of protocol version " + std::to_string(kProtocolVersion) + rule;
  return "the controller sent " + std::string(message->name) + " (type " + typeByteText(byte) +
         "), a message only a host sends" + rule;
}

}  // namespace

HostSession::HostSession(StreamJob job, const Hello& hello, HostOptions options, std::int64_t nowMs)
    : job_(std::move(job)),
      hello_(hello),
      options_(options),
      startMs_(nowMs),
      lastHeardMs_(nowMs),
      deadlines_(sessionDeadlines(job_, hello_, options_)),
      progressMs_(nowMs) {
  report_.mode = job_.config.mode;
  report_.expectedPulses = job_.expectedPulses();
  // The look-ahead in entries: ticks of lookaheadS, or the knots up to lookaheadS and the
  // planner's window beyond them; never more than the buffer or the run holds.
  const double dt = hello_.timerPeriodUs * 1e-6;
  std::size_t lookahead = 0;
  if (job_.config.mode == StreamMode::Ticks) {
    lookahead = static_cast<std::size_t>(std::ceil(options_.lookaheadS / dt));
  } else {
    while (lookahead < job_.knots.size() && job_.knots[lookahead].time <= options_.lookaheadS)
      ++lookahead;
    lookahead += 4;
  }
  lookahead_ = std::min({lookahead, job_.entries(), std::size_t{hello_.bufferCapacity}});
  timeoutMs_ = options_.ackTimeoutMs;
}

// --- Sending ---

std::int64_t HostSession::transmit(const Frame& frame, std::int64_t nowMs,
                                   std::vector<Frame>& out) {
  out.push_back(frame);
  const std::size_t bytes = kFrameHeaderSize + frame.payload.size() + kFrameTrailerSize;
  ++report_.framesSent;
  report_.bytesSent += static_cast<long>(bytes);
  lastSentMs_ = nowMs;
  // On a slow link a frame leaves after the bytes ahead of it: its wait for the ACK starts then.
  departsMs_ = std::max(departsMs_, static_cast<double>(nowMs));
  if (options_.linkBytesPerS > 0) departsMs_ += 1000.0 * bytes / options_.linkBytesPerS;
  return static_cast<std::int64_t>(std::ceil(departsMs_));
}

void HostSession::measured(double sampleMs) {
  // RFC 6298: the smoothed round trip and its variation.
  if (srttMs_ < 0) {
    srttMs_ = sampleMs;
    rttvarMs_ = sampleMs / 2;
  } else {
    rttvarMs_ = 0.75 * rttvarMs_ + 0.25 * std::fabs(srttMs_ - sampleMs);
    srttMs_ = 0.875 * srttMs_ + 0.125 * sampleMs;
  }
  timeoutMs_ = std::clamp(srttMs_ + 4 * rttvarMs_, static_cast<double>(kMinAckTimeoutMs),
                          static_cast<double>(options_.ackTimeoutMs));
}

void HostSession::send(MessageType type, std::vector<std::uint8_t> payload, std::size_t entries,
                       std::int64_t nowMs, std::vector<Frame>& out) {
  // Which messages are sequenced is the message table's: any other carries the number of the last
  // sequenced frame and is not waited for.
  if (!describe(type).sequenced) {
    transmit({type, static_cast<std::uint16_t>(sequence_ - 1), std::move(payload)}, nowMs, out);
    return;
  }
  InFlight flight{{type, sequence_++, std::move(payload)}, nextEntry_, entries, nowMs, 0};
  nextEntry_ += entries;
  flight.sentMs = transmit(flight.frame, nowMs, out);
  unacked_.push_back(std::move(flight));
}

Frame HostSession::dataFrame(std::size_t count) {
  if (job_.config.mode == StreamMode::Ticks) {
    Ticks ticks{static_cast<std::uint32_t>(nextEntry_), {}};
    ticks.pulses.assign(job_.ticks.pulses.begin() + nextEntry_,
                        job_.ticks.pulses.begin() + nextEntry_ + count);
    return {MessageType::Ticks, 0, encodePayload(ticks)};
  }
  Knots knots{static_cast<std::uint32_t>(nextEntry_), {}};
  knots.knots.assign(job_.knots.begin() + nextEntry_, job_.knots.begin() + nextEntry_ + count);
  return {MessageType::Knots, 0, encodePayload(knots)};
}

std::size_t HostSession::entriesInFlight() const {
  std::size_t entries = 0;
  for (const InFlight& flight : unacked_) entries += flight.entries;
  return entries;
}

std::vector<Frame> HostSession::poll(std::int64_t nowMs) {
  std::vector<Frame> out;
  if (finished()) return out;
  // EstopAsked -> EstopSent: ESTOP goes out at once, ahead of everything (the stopping phase
  // begins), and again each resend timeout until a STATUS shows the controller acted on it (it
  // is not acknowledged, and may be lost).
  if (stop_ == StopPhase::EstopAsked ||
      (stop_ == StopPhase::EstopSent && nowMs - estopSentMs_ >= timeoutMs_)) {
    if (stop_ == StopPhase::EstopSent)
      ++report_.resends;
    else
      stoppingSinceMs_ = nowMs;
    send(MessageType::Estop, {}, 0, nowMs, out);
    stop_ = StopPhase::EstopSent;
    estopSentMs_ = nowMs;
  }
  if (nowMs - lastHeardMs_ > kSilenceMs) {
    end("link lost: nothing from the controller for " + std::to_string(kSilenceMs / 1000) + " s",
        nowMs);
    return out;
  }
  if (refusal_ && nowMs - refusedMs_ > kRefusalMs) {
    end(*refusal_, nowMs);
    return out;
  }
  // Running -> Finishing: the run is accepted whole; the controller has its remaining time,
  // doubled, and the floor to report the end.
  if (phase_ == SessionPhase::Running && nextEntry_ == job_.entries() && unacked_.empty()) {
    phase_ = SessionPhase::Finishing;
    finishingSinceMs_ = nowMs;
    finishMs_ = deadlines_.finishMs(
        job_.ticks.pulses.size() -
        std::min<std::size_t>(job_.ticks.pulses.size(), status_ ? status_->executedTicks : 0));
  }
  if (const std::optional<std::string> late = overdue(nowMs)) {
    end(*late, nowMs);
    return out;
  }
  // A frame unacknowledged too long: the unacknowledged frames again, as they were (go-back-N;
  // one may have been accepted with its ACK lost: the same number must carry the same entries).
  if (!unacked_.empty() && nowMs - unacked_.front().sentMs >= timeoutMs_) {
    if (unacked_.front().resends >= options_.maxResends) {
      end("link lost: " + std::string(messageName(unacked_.front().frame.type)) + " " +
              std::to_string(unacked_.front().frame.sequence) + " unacknowledged after " +
              std::to_string(options_.maxResends) + " resends",
          nowMs);
      return out;
    }
    for (InFlight& flight : unacked_) {
      ++flight.resends;
      ++report_.resends;
      flight.sentMs = transmit(flight.frame, nowMs, out);
    }
    // Until a frame sent once is acknowledged, each timeout waits twice as long (Karn).
    timeoutMs_ = std::min(2 * timeoutMs_, static_cast<double>(options_.ackTimeoutMs));
  }
  // CONFIG first, alone, until it is acknowledged (Configuring -> Filling in acknowledge()).
  if (phase_ == SessionPhase::Configuring) {
    if (unacked_.empty()) send(MessageType::Config, encodePayload(job_.config), 0, nowMs, out);
    return out;
  }
  // Entries within the credit and the window.
  const std::size_t perFrame =
      job_.config.mode == StreamMode::Ticks ? kMaxTicksPerFrame : kMaxKnotsPerFrame;
  while (stop_ == StopPhase::None && !refusal_ && nextEntry_ < job_.entries() &&
         static_cast<int>(unacked_.size()) < options_.window) {
    const std::size_t inFlight = entriesInFlight();
    if (credit_ <= inFlight) break;
    const std::size_t count = std::min({credit_ - inFlight, perFrame, job_.entries() - nextEntry_});
    Frame frame = dataFrame(count);
    send(frame.type, std::move(frame.payload), count, nowMs, out);
  }
  // Filling -> Running: START once the look-ahead is buffered (never after a stop was asked).
  if (phase_ == SessionPhase::Filling && stop_ == StopPhase::None && nextEntry_ >= lookahead_ &&
      static_cast<int>(unacked_.size()) < options_.window) {
    send(MessageType::Start, {}, 0, nowMs, out);
    phase_ = SessionPhase::Running;
    progressMs_ = nowMs;
  }
  // StopAsked -> StopSent: STOP, once configured; the stopping phase begins unless a safe stop
  // began it.
  if (stop_ == StopPhase::StopAsked) {
    send(MessageType::Stop, {}, 0, nowMs, out);
    stop_ = StopPhase::StopSent;
    if (!stoppingSinceMs_) stoppingSinceMs_ = nowMs;
  }
  // A heartbeat when there was nothing else to say for a quarter of the link timeout.
  const std::int64_t quiet = std::max<std::int64_t>(1, job_.config.linkTimeoutMs / 4);
  if (out.empty() && nowMs - lastSentMs_ >= quiet)
    send(MessageType::Heartbeat, encodePayload(Heartbeat{static_cast<std::uint32_t>(nowMs)}), 0,
         nowMs, out);
  return out;
}

// --- Receiving ---

bool HostSession::acknowledge(std::uint16_t sequence, std::int64_t nowMs) {
  const auto found = std::find_if(unacked_.begin(), unacked_.end(), [&](const InFlight& flight) {
    return flight.frame.sequence == sequence;
  });
  if (found == unacked_.end()) return false;
  // Before START, each frame accepted is the progress of configuring and filling.
  if (phase_ == SessionPhase::Configuring || phase_ == SessionPhase::Filling) progressMs_ = nowMs;
  for (auto it = unacked_.begin(); it <= found; ++it) {
    // Configuring -> Filling: CONFIG acknowledged.
    if (it->frame.type == MessageType::Config && phase_ == SessionPhase::Configuring)
      phase_ = SessionPhase::Filling;
    if (rewoundTo_ == it->frame.sequence) rewoundTo_.reset();
  }
  unacked_.erase(unacked_.begin(), found + 1);
  return true;
}

void HostSession::rewind(std::uint16_t sequence) {
  const auto found = std::find_if(unacked_.begin(), unacked_.end(), [&](const InFlight& flight) {
    return flight.frame.sequence == sequence;
  });
  if (found == unacked_.end()) return;
  rewoundTo_ = sequence;
  // Everything from `sequence` on is rebuilt and sent again by poll().
  report_.resends += static_cast<long>(unacked_.end() - found);
  nextEntry_ = found->firstEntry;
  sequence_ = sequence;
  // Running -> Filling and StopSent -> StopAsked: START or STOP was not accepted, and goes
  // again (START only while no stop is asked).
  for (auto it = found; it != unacked_.end(); ++it) {
    if (it->frame.type == MessageType::Start && phase_ == SessionPhase::Running)
      phase_ = SessionPhase::Filling;
    if (it->frame.type == MessageType::Stop && stop_ == StopPhase::StopSent)
      stop_ = StopPhase::StopAsked;
  }
  if (found->frame.type == MessageType::Config) {
    unacked_.clear();  // CONFIG itself is sent again by poll()
    return;
  }
  unacked_.erase(found, unacked_.end());
}

void HostSession::receive(const Frame& frame, std::int64_t nowMs) {
  if (finished()) return;
  lastHeardMs_ = nowMs;
  // A type no controller sends is a fault of the controller or the line (one that echoes the
  // host's frames), never ignored.
  if (const std::optional<std::string> why = notAControllersMessage(frame.type))
    return end(*why, nowMs);
  try {
    switch (frame.type) {
      case MessageType::Ack: {
        const Ack ack = decodeAck(frame.payload);
        // A frame sent once and acknowledged is a round trip measured (a resent one is not).
        for (const InFlight& flight : unacked_)
          if (flight.frame.sequence == ack.sequence && flight.resends == 0)
            measured(static_cast<double>(std::max<std::int64_t>(0, nowMs - flight.sentMs)));
        if (acknowledge(ack.sequence, nowMs)) credit_ = ack.credit;
        break;
      }
      case MessageType::Nak:
        onNak(decodeNak(frame.payload), nowMs);
        break;
      case MessageType::Status:
        onStatus(decodeStatus(frame.payload), nowMs);
        break;
      default:
        break;  // HELLO (ignored during a session) and HEARTBEAT: the link is alive
    }
  } catch (const Error& e) {
    end(std::string("the controller sent a bad ") + std::string(messageName(frame.type)) + ": " +
            e.what(),
        nowMs);
  }
}

void HostSession::onNak(const Nak& nak, std::int64_t nowMs) {
  ++report_.naks;
  // What was refused: CONFIG while configuring (it goes alone; a NAK names the number the
  // controller expects, not the refused frame's), else the frame at the number named.
  const std::string refused = phase_ == SessionPhase::Configuring && !unacked_.empty()
                                  ? "CONFIG " + std::to_string(unacked_.front().frame.sequence)
                                  : "frame " + std::to_string(nak.sequence);
  switch (nak.reason) {
    case NakReason::OutOfSequence:
    case NakReason::NoCredit:
      // What precedes the expected number was accepted; the rest is sent again within the credit
      // (once: the NAKs of frames sent before the rewind name the same number).
      acknowledge(static_cast<std::uint16_t>(nak.sequence - 1), nowMs);
      if (rewoundTo_ == nak.sequence) return;
      credit_ = nak.credit;
      rewind(nak.sequence);
      return;
    case NakReason::WrongState:
      // After a fault the controller refuses entries: its STATUS tells which fault.
      if (!refusal_) {
        refusal_ = "the controller refused " + refused + ": WrongState";
        refusedMs_ = nowMs;
      }
      return;
    default:
      end("the controller refused " + refused + ": " + nakReasonName(nak.reason) +
              " (its log says why)",
          nowMs);
  }
}

void HostSession::onStatus(const Status& status, std::int64_t nowMs) {
  if (phase_ == SessionPhase::Configuring) return;  // a STATUS of the session before ours
  // A period executed is the progress of running; a safe stop (or a stop's start) begins the
  // stopping phase; EstopSent -> EstopAnswered: a STATUS of a controller stopping answers ESTOP.
  if (status.executedTicks > (status_ ? status_->executedTicks : 0)) progressMs_ = nowMs;
  const bool stopping = status.state == ControllerState::Stopping ||
                        status.state == ControllerState::Stopped ||
                        status.state == ControllerState::Faulted;
  if (status.state == ControllerState::Stopping && !stoppingSinceMs_) stoppingSinceMs_ = nowMs;
  if (stop_ == StopPhase::EstopSent && (stopping || (status.faults & kFaultEstop)))
    stop_ = StopPhase::EstopAnswered;
  status_ = status;
  for (std::size_t i = 0; i < kAxes; ++i) report_.controllerPulses[i] = status.pulses[i];
  // STATUS is a cumulative acknowledgement: a lost ACK need not be resent for.
  if (acknowledge(status.lastAccepted, nowMs) || unacked_.empty()) credit_ = status.bufferFree;

  if (status.state == ControllerState::Faulted) {
    report_.faults = faultNames(status.faults);
    if (status.faults & kFaultUnderrun) ++report_.underruns;
    end("the controller stopped safely after a fault: " + faultText(status.faults) + ", at tick " +
            std::to_string(status.executedTicks) + " of " +
            std::to_string(job_.ticks.pulses.size()) + "; encoder at " +
            countsText(report_.controllerPulses) + ", the plan ends at " +
            countsText(report_.expectedPulses),
        nowMs);
    return;
  }
  if (status.state != ControllerState::Stopped) return;
  // Stopped short of the plan's end: entries not yet sent or accepted, or a STOP that came after
  // the whole run was buffered (a run that ended before its STOP took effect is at the counts).
  if (nextEntry_ < job_.entries() || !unacked_.empty() ||
      (stop_ != StopPhase::None && (status.executedTicks != job_.ticks.pulses.size() ||
                                    report_.controllerPulses != report_.expectedPulses))) {
    end("stopped at tick " + std::to_string(status.executedTicks) + " of " +
            std::to_string(job_.ticks.pulses.size()) + " (STOP); encoder at " +
            countsText(report_.controllerPulses),
        nowMs);
    return;
  }
  if (status.executedTicks != job_.ticks.pulses.size()) {
    end("the controller reports " + std::to_string(status.executedTicks) +
            " ticks executed, the run has " + std::to_string(job_.ticks.pulses.size()),
        nowMs);
    return;
  }
  if (report_.controllerPulses != report_.expectedPulses) {
    end("the controller ended at " + countsText(report_.controllerPulses) +
            " pulses, the plan at " + countsText(report_.expectedPulses),
        nowMs);
    return;
  }
  report_.ok = true;
  end("", nowMs);
}

void HostSession::linkLost(const std::string& why, std::int64_t nowMs) {
  end(why, nowMs);
}

void HostSession::requestStop() {
  // None -> StopAsked; a stop already asked (or an ESTOP) stays as it is.
  if (stop_ == StopPhase::None) stop_ = StopPhase::StopAsked;
}

void HostSession::requestEstop() {
  // None, StopAsked or StopSent -> EstopAsked (an ESTOP supersedes a STOP); an ESTOP already
  // asked stays as it is.
  if (stop_ == StopPhase::None || stop_ == StopPhase::StopAsked || stop_ == StopPhase::StopSent)
    stop_ = StopPhase::EstopAsked;
}

void HostSession::abandon(std::int64_t nowMs) {
  end("ended by a third stop request before the controller came to rest: " + controllerAt() +
          " (it may still be moving)",
      nowMs);
}

// --- Deadlines ---

std::string HostSession::controllerAt() const {
  if (!status_) return "the controller has sent no STATUS of this session";
  return std::string("the controller reports ") + stateName(status_->state) + " at tick " +
         std::to_string(status_->executedTicks) + " of " + std::to_string(job_.ticks.pulses.size());
}

std::optional<std::string> HostSession::overdue(std::int64_t nowMs) {
  // "timed out PHASE: WHAT within D s (the phase's deadline); WHERE".
  const auto late = [](const std::string& phase, const std::string& what, std::int64_t deadlineMs,
                       const std::string& where) {
    return "timed out " + phase + ": " + what + " within " + fmt(deadlineMs / 1000.0) +
           " s (the phase's deadline); " + where;
  };
  if (stoppingSinceMs_) {
    if (nowMs - *stoppingSinceMs_ <= deadlines_.stopMs) return std::nullopt;
    // (poll() sends an ESTOP asked before it looks at the deadlines: never EstopAsked here.)
    const bool estopSent = stop_ == StopPhase::EstopSent || stop_ == StopPhase::EstopAnswered;
    const char* answer = estopSent                      ? "the answer to ESTOP"
                         : stop_ == StopPhase::StopSent ? "the answer to STOP"
                                                        : "the end of the controller's safe stop";
    return late(std::string("waiting for ") + answer, "not at rest", deadlines_.stopMs,
                controllerAt());
  }
  if (phase_ == SessionPhase::Configuring) {
    if (nowMs - progressMs_ <= deadlines_.linkMs) return std::nullopt;
    return late("configuring", "no ACK of CONFIG", deadlines_.linkMs, controllerAt());
  }
  if (phase_ == SessionPhase::Filling) {
    if (nowMs - progressMs_ <= deadlines_.linkMs) return std::nullopt;
    return late("waiting for credit", "no entry accepted", deadlines_.linkMs,
                std::to_string(nextEntry_) + " of " + std::to_string(job_.entries()) +
                    " entries sent, credit " + std::to_string(credit_) + " of a " +
                    std::to_string(hello_.bufferCapacity) + "-entry buffer");
  }
  // Until the run's last period is executed; then only the final STATUS is awaited.
  const bool allExecuted = status_ && status_->executedTicks >= job_.ticks.pulses.size();
  if (!allExecuted && nowMs - progressMs_ > deadlines_.runMs)
    return late("waiting for execution", "no period executed", deadlines_.runMs, controllerAt());
  if (phase_ == SessionPhase::Finishing && nowMs - finishingSinceMs_ > finishMs_)
    return late("waiting for the final STATUS", "no Stopped at the end of the run", finishMs_,
                controllerAt());
  return std::nullopt;
}

void HostSession::end(const std::string& error, std::int64_t nowMs) {
  // Any phase -> Finished, once.
  if (finished()) return;
  phase_ = SessionPhase::Finished;
  report_.error = error;
  report_.durationS = (nowMs - startMs_) * 1e-3;
}

StreamProgress HostSession::progress() const {
  StreamProgress p;
  p.entriesSent = nextEntry_;
  p.entries = job_.entries();
  p.ticks = job_.ticks.pulses.size();
  p.bufferCapacity = hello_.bufferCapacity;
  p.resends = report_.resends;
  // Acknowledged: every entry before the oldest frame still in flight.
  p.ticksAccepted = job_.ticksOf(unacked_.empty() ? nextEntry_ : unacked_.front().firstEntry);
  if (status_) {
    p.state = status_->state;
    p.executedTicks = status_->executedTicks;
    p.bufferFill = status_->bufferFill;
    p.pulses = status_->pulses;
  }
  return p;
}

}  // namespace trajlab
