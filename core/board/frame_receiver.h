#pragma once
// The board's frame receiver (resources/protocol/trajlab-controller-protocol.md, "Frames"): bytes
// in one at a time with the time they came, frames out of a 1033-byte buffer. It searches for
// the sync 0xA5 0x5A, checks the header as soon as its 7 bytes are in (oversize, unknown type,
// bad length) and the CRC when the frame is whole; after a rejection it searches again from the
// byte after the rejected sync, so a good frame that begins inside a bad one is found. A frame
// begun and then silent for more than 50 ms between two bytes is truncated and dropped.
// No clock of its own: the caller passes the time of each byte.

#include <stdint.h>

#include "board/crc16.h"

namespace trajlab {
namespace board {

constexpr uint8_t kSync0 = 0xA5;
constexpr uint8_t kSync1 = 0x5A;
constexpr uint16_t kHeaderSize = 7;     // sync, length, type, sequence [bytes]
constexpr uint16_t kCrcSize = 2;        // [bytes]
constexpr uint16_t kMaxPayload = 1024;  // [bytes]
constexpr uint16_t kMaxFrame = kHeaderSize + kMaxPayload + kCrcSize;  // 1033 bytes
constexpr uint32_t kInterByteTimeoutMs = 50;  // silence that truncates a begun frame [ms]

// What the receiver made of the bytes it holds.
enum class FrameEvent : uint8_t {
  None,         // nothing more until more bytes come
  Frame,        // a good frame: type(), sequence(), payload() until the next call
  Garbage,      // bytes before a sync that belong to no frame, skipped
  Oversize,     // a header whose length exceeds 1024
  UnknownType,  // a header whose type is no message's
  BadLength,    // a header whose length is no size its type allows
  BadCrc,       // a whole frame whose CRC differs
  Truncated,    // a frame begun, then silent for more than 50 ms: dropped
};

// Whether `length` [bytes] is a payload size message type `type` allows (the message table,
// link/message_table.h); false for a type no message has.
bool payloadSizeAllowed(uint8_t type, uint16_t length);

class FrameReceiver {
 public:
  // One byte received at `nowMs` [ms, wrapping]. Take the events with `next` after each byte
  // for which `eventsDue` holds. Inline: a frame's payload bytes take this path only (the main
  // loop keeps up with a link running flat out while the step interrupts take their share).
  void push(uint8_t byte, uint32_t nowMs) {
    if (frameOut_ || (held_ > 0 && nowMs - lastByteMs_ > kInterByteTimeoutMs))
      return pushAfterFrameOrSilence(byte, nowMs);
    lastByteMs_ = nowMs;
    append(byte);
  }
  // Whether `next` may have an event: not while the payload of a checked header is coming.
  bool eventsDue() const { return whole_ == 0 || held_ >= whole_ || truncated_ || frameOut_; }

  // The next event of the bytes held; None when more bytes are needed. After Frame the frame's
  // fields are valid until the next call to push or next.
  FrameEvent next();

  uint8_t type() const { return buffer_[4]; }
  uint16_t sequence() const { return static_cast<uint16_t>(buffer_[5] | (buffer_[6] << 8)); }
  uint16_t payloadSize() const { return static_cast<uint16_t>(buffer_[2] | (buffer_[3] << 8)); }
  const uint8_t* payload() const { return buffer_ + kHeaderSize; }

 private:
  // push after a frame was handed out (it is dropped) or after a silence (what is held is
  // truncated).
  void pushAfterFrameOrSilence(uint8_t byte, uint32_t nowMs);
  // Appends a byte; the CRC goes on once the header is checked. The buffer never holds more than
  // a frame: next() resolves a frame as soon as it is whole.
  void append(uint8_t byte) {
    if (held_ == kMaxFrame) return;
    buffer_[held_++] = byte;
    if (whole_ != 0 && held_ <= whole_ - kCrcSize) crc_ = crc16Update(crc_, byte);
  }
  // Drops the first `count` bytes held; the header is to be checked again.
  void drop(uint16_t count);

  uint16_t held_ = 0;  // bytes in buffer_
  // Once the header is checked: the whole frame's size, and the CRC of its bytes so far (each
  // byte is added as it comes, so a frame's last byte costs no more than the others).
  uint16_t whole_ = 0;
  uint16_t crc_ = 0;
  uint32_t lastByteMs_ = 0;  // when the last byte came [ms]
  bool frameOut_ = false;    // the frame at buffer_[0] was handed out: drop it next
  bool truncated_ = false;   // a Truncated event to report first
  // The bytes held, from a candidate sync on; last, as the AVR reaches a member within 63 bytes
  // of `this` in one instruction.
  uint8_t buffer_[kMaxFrame];
};

}  // namespace board
}  // namespace trajlab
