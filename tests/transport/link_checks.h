#pragma once
// Helpers for link tests: every byte value, reading until a count arrives or the link closes,
// within a deadline (waits for a condition, never a fixed sleep).

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "link/byte_link.h"
#include "support/hang_deadline.h"

namespace trajlab {

using Bytes = std::vector<std::uint8_t>;

inline constexpr int kTestDeadlineMs = kHangMs;  // the longest a test waits for bytes [ms]

// 0x00, 0x01, …, 0xFF.
inline Bytes allByteValues() {
  Bytes bytes(256);
  for (int i = 0; i < 256; ++i) bytes[i] = static_cast<std::uint8_t>(i);
  return bytes;
}

// `count` bytes with a pattern that shows a lost or reordered byte.
inline Bytes burst(std::size_t count) {
  Bytes bytes(count);
  for (std::size_t i = 0; i < count; ++i)
    bytes[i] = static_cast<std::uint8_t>((i * 7 + i / 256) & 0xFF);
  return bytes;
}

// Reads `from` until `count` bytes came (or the deadline passed), reading `sender` meanwhile
// (with no wait, dropping what it gets) so that bytes it still queues go out. Returns what came.
inline Bytes readCount(ByteLink& from, std::size_t count, ByteLink* sender = nullptr) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(kTestDeadlineMs);
  Bytes got;
  while (got.size() < count && std::chrono::steady_clock::now() < deadline) {
    const Bytes chunk = from.read(10);
    got.insert(got.end(), chunk.begin(), chunk.end());
    if (sender != nullptr) sender->read(0);
  }
  return got;
}

// Reads `from` until it throws LinkClosed (or the deadline passed): the message, "" if it did
// not close. The bytes read before go to `before`.
inline std::string readUntilClosed(ByteLink& from, Bytes* before = nullptr) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(kTestDeadlineMs);
  while (std::chrono::steady_clock::now() < deadline) {
    try {
      const Bytes chunk = from.read(10);
      if (before != nullptr) before->insert(before->end(), chunk.begin(), chunk.end());
    } catch (const LinkClosed& closed) {
      return closed.what();
    }
  }
  return "";
}

}  // namespace trajlab
