#include "board/frame_receiver.h"

#include "board/wire.h"
#include "link/message_table.h"

namespace trajlab {
namespace board {

namespace {

// The payload size rule of a message: `fixed` bytes, plus `fewest` … `most` entries of `entry`
// bytes when `entry` > 0 (HELLO: 0 or 1 name of 16 bytes; KNOTS, TICKS: 1 … their most).
struct SizeRule {
  uint16_t fixed;
  uint8_t entry;
  uint8_t fewest;
  uint8_t most;
};

// The rules in type-byte order (type 0x01 first), from the one message table.
constexpr SizeRule kSizeRules[] = {
#define TRAJLAB_BOARD_SIZE_RULE(enumerator, byte, name, direction, sequenced, fixed, entry, \
                                fewest, most)                                               \
  {fixed, entry, fewest, most},
    TRAJLAB_WIRE_MESSAGES(TRAJLAB_BOARD_SIZE_RULE)
#undef TRAJLAB_BOARD_SIZE_RULE
};
constexpr uint8_t kTypeCount = sizeof kSizeRules / sizeof kSizeRules[0];

}  // namespace

bool payloadSizeAllowed(uint8_t type, uint16_t length) {
  if (type < 1 || type > kTypeCount) return false;
  const SizeRule& rule = kSizeRules[type - 1];
  if (rule.entry == 0) return length == rule.fixed;
  if (length < rule.fixed || (length - rule.fixed) % rule.entry != 0) return false;
  const uint16_t entries = static_cast<uint16_t>((length - rule.fixed) / rule.entry);
  return entries >= rule.fewest && entries <= rule.most;
}

void FrameReceiver::pushAfterFrameOrSilence(uint8_t byte, uint32_t nowMs) {
  if (frameOut_) {
    drop(whole_);
    frameOut_ = false;
  }
  // A frame begun and silent for too long is dropped whole; the new byte starts afresh.
  if (held_ > 0 && nowMs - lastByteMs_ > kInterByteTimeoutMs) {
    drop(held_);
    truncated_ = true;
  }
  lastByteMs_ = nowMs;
  append(byte);
}

void FrameReceiver::drop(uint16_t count) {
  whole_ = 0;
  if (count >= held_) {
    held_ = 0;
    return;
  }
  held_ = static_cast<uint16_t>(held_ - count);
  for (uint16_t i = 0; i < held_; ++i) buffer_[i] = buffer_[i + count];
}

FrameEvent FrameReceiver::next() {
  if (frameOut_) {
    drop(whole_);
    frameOut_ = false;
  }
  if (truncated_) {
    truncated_ = false;
    return FrameEvent::Truncated;
  }
  if (whole_ == 0) {
    if (held_ == 0) return FrameEvent::None;
    // Garbage: everything before the next 0xA5, or a 0xA5 not followed by 0x5A.
    if (buffer_[0] != kSync0 || (held_ >= 2 && buffer_[1] != kSync1)) {
      uint16_t skip = 1;
      while (skip < held_ && buffer_[skip] != kSync0) ++skip;
      drop(skip);
      return FrameEvent::Garbage;
    }
    if (held_ < kHeaderSize) return FrameEvent::None;
    // The header, checked before the payload is waited for.
    const uint16_t length = payloadSize();
    FrameEvent rejection = FrameEvent::None;
    if (length > kMaxPayload)
      rejection = FrameEvent::Oversize;
    else if (type() < 1 || type() > kTypeCount)
      rejection = FrameEvent::UnknownType;
    else if (!payloadSizeAllowed(type(), length))
      rejection = FrameEvent::BadLength;
    if (rejection != FrameEvent::None) {
      // The search resumes at the byte after the rejected sync.
      drop(1);
      return rejection;
    }
    whole_ = static_cast<uint16_t>(kHeaderSize + length + kCrcSize);
    const uint16_t covered = held_ < whole_ - kCrcSize ? held_ : whole_ - kCrcSize;
    crc_ = crc16(buffer_ + 2, static_cast<uint16_t>(covered - 2));
  }
  if (held_ < whole_) return FrameEvent::None;
  if (crc_ == loadU16(buffer_ + whole_ - kCrcSize)) {
    frameOut_ = true;
    return FrameEvent::Frame;
  }
  drop(1);
  return FrameEvent::BadCrc;
}

}  // namespace board
}  // namespace trajlab
