#pragma once
// A fuzz input of the link targets as a script of what the peer does, step after step; each step
// is an opcode byte (its value mod 4) and its operands, little-endian:
//   0 bytes  n:u8, then n bytes         raw bytes on the wire: garbage, partial or corrupt frames
//   1 frame  type:u8 sequence:u16 n:u16 (mod kMaxFrameLength + 1), then n payload bytes: one
//            frame with a right CRC, whatever its type and length (so that the bytes get past
//            the CRC to the decoder's other checks and to the messages)
//   2 wait   n:u16                      n ms pass (the emulator: n timer periods of 1 ms)
//   3 act    a:u8                       the target's action a (a STOP, a link loss, …)
// Operands cut short by the input's end take what is left. record_link_seeds writes the frames
// of real sessions this way (tests/fuzz/seeds/host_link, emulator_link).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "link/frame.h"

namespace trajlab::fuzz {

// The payload lengths a frame step may claim: up to a few bytes past the largest.
inline constexpr std::size_t kMaxFrameLength = kMaxPayloadSize + 8;

struct Step {
  enum class Kind { Bytes, Wait, Act };
  Kind kind = Kind::Bytes;
  std::vector<std::uint8_t> bytes;  // Bytes: what arrives
  unsigned value = 0;               // Wait: [ms]; Act: the action
};

class LinkScript {
 public:
  explicit LinkScript(std::span<const std::uint8_t> input) : input_(input) {}

  // The next step, or nothing at the end of the input.
  std::optional<Step> next() {
    if (at_ >= input_.size()) return std::nullopt;
    switch (input_[at_++] % 4) {
      case 0:
        return Step{Step::Kind::Bytes, take(byte()), 0};
      case 1: {
        const std::uint8_t type = byte();
        const auto sequence = static_cast<std::uint16_t>(u16());
        const std::vector<std::uint8_t> payload = take(u16() % (kMaxFrameLength + 1));
        return Step{Step::Kind::Bytes, frameBytes(type, sequence, payload), 0};
      }
      case 2:
        return Step{Step::Kind::Wait, {}, u16()};
      default:
        return Step{Step::Kind::Act, {}, byte()};
    }
  }

 private:
  std::uint8_t byte() { return at_ < input_.size() ? input_[at_++] : 0; }
  unsigned u16() { return byte() | unsigned{byte()} << 8; }
  std::vector<std::uint8_t> take(std::size_t n) {
    n = std::min(n, input_.size() - at_);
    std::vector<std::uint8_t> bytes(input_.begin() + at_, input_.begin() + at_ + n);
    at_ += n;
    return bytes;
  }
  std::span<const std::uint8_t> input_;
  std::size_t at_ = 0;
};

// The steps a recorded session writes: one frame, and a wait of `ms` [ms] (in steps of at most
// 65535 ms).
inline void appendFrameStep(std::vector<std::uint8_t>& script, const Frame& frame) {
  const std::size_t n = frame.payload.size();
  script.insert(script.end(), {1, static_cast<std::uint8_t>(frame.type),
                               static_cast<std::uint8_t>(frame.sequence),
                               static_cast<std::uint8_t>(frame.sequence >> 8),
                               static_cast<std::uint8_t>(n), static_cast<std::uint8_t>(n >> 8)});
  script.insert(script.end(), frame.payload.begin(), frame.payload.end());
}

inline void appendWaitStep(std::vector<std::uint8_t>& script, long ms) {
  for (; ms > 0; ms -= 65535) {
    const long step = std::min(ms, 65535L);
    script.insert(script.end(),
                  {2, static_cast<std::uint8_t>(step), static_cast<std::uint8_t>(step >> 8)});
  }
}

}  // namespace trajlab::fuzz
