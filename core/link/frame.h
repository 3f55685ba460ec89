#pragma once
// Frames of the controller protocol, version 1 (resources/protocol/trajlab-controller-protocol.md,
// "Frames"): sync 0xA5 0x5A, length (u16), type (u8), sequence (u16), payload, CRC-16 (u16) over
// length … payload; every field little-endian. `encodeFrame` writes one; `FrameDecoder` reads a
// byte stream in chunks of any size, yields the good frames, reports every malformed one and
// resynchronises on the next sync.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "link/message_type.h"

namespace trajlab {

inline constexpr std::uint8_t kSync0 = 0xA5;          // first sync byte
inline constexpr std::uint8_t kSync1 = 0x5A;          // second sync byte
inline constexpr std::size_t kFrameHeaderSize = 7;    // sync, length, type, sequence [bytes]
inline constexpr std::size_t kFrameTrailerSize = 2;   // the CRC [bytes]
inline constexpr std::size_t kMaxPayloadSize = 1024;  // largest payload [bytes]
inline constexpr std::size_t kMaxFrameSize =          // largest frame [bytes]: 1033
    kFrameHeaderSize + kMaxPayloadSize + kFrameTrailerSize;

// Every message's largest payload fits a frame; for KNOTS and TICKS one entry more would not:
// their most entries are the most a frame holds.
constexpr bool messageSizesFitAFrame() {
  for (const MessageDescriptor& message : kMessages) {
    const PayloadSize size = message.size;
    if (size.fixed + size.entry * size.maxEntries > kMaxPayloadSize) return false;
    if (size.minEntries > 0 && size.fixed + size.entry * (size.maxEntries + 1) <= kMaxPayloadSize)
      return false;
  }
  return true;
}
static_assert(messageSizesFitAFrame(), "a message's entries must be the most a frame holds");

// One frame as the codec sees it: the type, the sender's sequence number and the payload.
struct Frame {
  MessageType type;                   // the message the payload holds
  std::uint16_t sequence = 0;         // the sender's sequence number (mod 65536)
  std::vector<std::uint8_t> payload;  // the message's bytes, `payloadSizeFits(type, size)`
  bool operator==(const Frame&) const = default;
};

// The bytes of `frame` on the wire. Throws Error "TICKS: payload of 3 bytes is not a size TICKS
// allows (8 + 4·k bytes, k ≥ 1)" for a payload its type does not allow (never oversize).
std::vector<std::uint8_t> encodeFrame(const Frame& frame);
// The bytes of a frame of any type byte and payload length up to 65535, unchecked (with its right
// CRC): what a faulty peer may send, for tests and the fuzz targets. encodeFrame checks, then
// writes these.
std::vector<std::uint8_t> frameBytes(std::uint8_t type, std::uint16_t sequence,
                                     std::span<const std::uint8_t> payload);

// What was wrong with bytes the decoder rejected.
enum class FrameFault {
  BadCrc,             // the CRC does not match the frame's bytes
  BadLength,          // the length is not a payload size the type allows
  Oversize,           // the length exceeds kMaxPayloadSize
  UnknownType,        // the type byte is no message's
  Truncated,          // the input ended (`flush`) inside a frame
  GarbageBeforeSync,  // bytes before a sync that belong to no frame
};

// Bytes the decoder rejected: the fault, how many bytes it covers, and a message that says why.
struct MalformedFrame {
  FrameFault fault;     // what was wrong
  std::size_t bytes;    // bytes covered [bytes]: the rejected header or frame, or the garbage
  std::string message;  // "bad CRC: frame says 0x1234, bytes give 0x29B1"
  bool operator==(const MalformedFrame&) const = default;
};

// One result of the decoder: a good frame or a rejection.
using DecodedItem = std::variant<Frame, MalformedFrame>;

// A streaming decoder: `feed` any chunks, then take `next` until it gives nothing. After a
// rejected header or frame it resumes the search for a sync one byte after the rejected sync, so
// a good frame that follows (or starts inside) a bad one is found; the bytes it skips doing so are
// part of the rejection, not garbage.
class FrameDecoder {
 public:
  // Appends `bytes` to the input.
  void feed(std::span<const std::uint8_t> bytes);

  // The next frame or rejection the input holds, or nothing until more bytes are fed.
  std::optional<DecodedItem> next();

  // Ends the input (the link closed or went quiet): the rejection of what is left (Truncated for
  // a frame begun, GarbageBeforeSync for stray bytes), or nothing when nothing is. Call after
  // `next` gives nothing; the decoder is then empty.
  std::optional<MalformedFrame> flush();

 private:
  std::optional<DecodedItem> reject(FrameFault fault, std::size_t bytes, std::string message);

  std::vector<std::uint8_t> input_;  // bytes not yet decoded, from `start_`
  std::size_t start_ = 0;            // the first undecoded byte in `input_`
  std::size_t garbage_ = 0;          // stray bytes skipped and not yet reported [bytes]
  bool resyncing_ = false;           // skipping the rest of a rejection: not counted as garbage
};

}  // namespace trajlab
