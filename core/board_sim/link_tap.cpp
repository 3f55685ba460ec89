#include "board_sim/link_tap.h"

#include "common/error.h"
#include "link/messages.h"

namespace trajlab {

namespace {

constexpr std::size_t kMaxPending = 64;        // unacknowledged TICKS kept (the window is 8)
constexpr double kStatusAfterConfigS = 0.002;  // a STATUS this soon after CONFIG may be older
constexpr double kRampGraceS = 0.1;  // a reported stop's ramp began at most this long before

}  // namespace

void LinkTap::byte(std::uint8_t value, bool fromHost, std::uint64_t cycle) {
  FrameDecoder& decoder = fromHost ? host_ : board_;
  if (fromHost) audit_.hostByte(cycle);
  decoder.feed({&value, 1});
  while (std::optional<DecodedItem> item = decoder.next()) {
    if (const Frame* frame = std::get_if<Frame>(&*item)) {
      try {
        fromHost ? hostFrame(*frame, cycle) : boardFrame(*frame, cycle);
      } catch (const Error&) {  // a payload that does not decode: the board refuses it too
        ++(fromHost ? badHost_ : badBoard_);
      }
    } else if (std::get<MalformedFrame>(*item).fault != FrameFault::GarbageBeforeSync) {
      ++(fromHost ? badHost_ : badBoard_);
    }
  }
}

void LinkTap::hostFrame(const Frame& frame, std::uint64_t cycle) {
  switch (frame.type) {
    case MessageType::Config: {
      const Config config = decodeConfig(frame.payload);
      if (config.mode != StreamMode::Ticks) return;
      pending_.clear();
      configAt_ = cycle;
      audit_.config(config.runLength, {config.axes[0].startPulses, config.axes[1].startPulses},
                    {config.axes[0].maxPulseAccel, config.axes[1].maxPulseAccel},
                    config.linkTimeoutMs);
      return;
    }
    case MessageType::Ticks: {
      Ticks ticks = decodeTicks(frame.payload);
      if (pending_.size() >= kMaxPending) pending_.erase(pending_.begin());
      pending_[frame.sequence] = {ticks.firstTick, std::move(ticks.pulses)};
      return;
    }
    case MessageType::Stop:
      return audit_.stopAt(cycle, "STOP from the host");
    case MessageType::Estop:
      return audit_.stopAt(cycle, "ESTOP from the host");
    default:
      return;
  }
}

void LinkTap::boardFrame(const Frame& frame, std::uint64_t cycle) {
  switch (frame.type) {
    case MessageType::Hello: {
      // timer_period_us at offset 4 (versions 1 and 2 alike).
      if (frame.payload.size() < 8) return;
      timerPeriodUs_ = std::uint32_t{frame.payload[4]} | std::uint32_t{frame.payload[5]} << 8 |
                       std::uint32_t{frame.payload[6]} << 16 |
                       std::uint32_t{frame.payload[7]} << 24;
      audit_.timerPeriod(std::uint64_t{timerPeriodUs_} * cpuHz_ / 1000000);
      return;
    }
    case MessageType::Ack:
      return accepted(decodeAck(frame.payload).sequence, cycle);
    case MessageType::Status: {
      const Status status = decodeStatus(frame.payload);
      accepted(status.lastAccepted, cycle);
      const bool stopping =
          status.state == ControllerState::Stopping || status.state == ControllerState::Faulted;
      if (stopping && cycle > configAt_ + static_cast<std::uint64_t>(kStatusAfterConfigS * cpuHz_))
        audit_.stopAt(cycle, "a stop the board reported", true,
                      static_cast<std::uint64_t>(kRampGraceS * cpuHz_));
      return;
    }
    default:
      return;
  }
}

// The board accepted frame `sequence` and the ones before it (within half the sequence space).
void LinkTap::accepted(std::uint16_t sequence, std::uint64_t cycle) {
  for (auto it = pending_.begin(); it != pending_.end();) {
    const auto behind = static_cast<std::uint16_t>(sequence - it->first);
    if (behind < 0x8000) {
      audit_.entries(it->second.first, it->second.pulses, cycle);
      it = pending_.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace trajlab
