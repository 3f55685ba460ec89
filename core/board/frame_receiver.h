#pragma once
// The board's frame receiver (resources/protocol/trajlab-controller-protocol.md, "Frames"): bytes
// in one at a time with the time they came, frames out of a 1033-byte buffer. It searches for
// the sync 0xA5 0x5A, checks the header as soon as its 7 bytes are in (oversize, unknown type,
// bad length) and the CRC when the frame is whole; after a rejection it searches again from the
// byte after the rejected sync, so a good frame that begins inside a bad one is found. A frame
// begun and then silent for more than 50 ms between two bytes is truncated and dropped.
// No clock of its own: the caller passes the time of each byte.

#include <stdint.h>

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
  // One byte received at `nowMs` [ms, wrapping]. Take the events with `next` after each byte.
  void push(uint8_t byte, uint32_t nowMs);

  // The next event of the bytes held; None when more bytes are needed. After Frame the frame's
  // fields are valid until the next call to push or next.
  FrameEvent next();

  uint8_t type() const { return buffer_[4]; }
  uint16_t sequence() const { return static_cast<uint16_t>(buffer_[5] | (buffer_[6] << 8)); }
  uint16_t payloadSize() const { return static_cast<uint16_t>(buffer_[2] | (buffer_[3] << 8)); }
  const uint8_t* payload() const { return buffer_ + kHeaderSize; }

 private:
  // Drops the first `count` bytes held.
  void drop(uint16_t count);

  uint8_t buffer_[kMaxFrame];  // the bytes held, from a candidate sync on
  uint16_t held_ = 0;          // bytes in buffer_
  uint32_t lastByteMs_ = 0;    // when the last byte came [ms]
  bool frameOut_ = false;      // the frame at buffer_[0] was handed out: drop it next
  bool truncated_ = false;     // a Truncated event to report first
};

}  // namespace board
}  // namespace trajlab
