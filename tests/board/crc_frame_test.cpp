// The board's CRC and frame receiver against the spec's check value and example frames, and
// against TrajLab's codec (core/link): what one encodes the other reads, byte for byte.

#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "board/board_messages.h"
#include "board/crc16.h"
#include "board/frame_receiver.h"
#include "link/crc16.h"
#include "link/frame.h"
#include "link/messages.h"

namespace trajlab::board_test {
namespace {

using Bytes = std::vector<std::uint8_t>;
using board::FrameEvent;
using board::FrameReceiver;

// The events `bytes` give, fed one at a time `gapMs` apart from time 0.
std::vector<FrameEvent> events(FrameReceiver& receiver, const Bytes& bytes, std::uint32_t gapMs = 0,
                               std::uint32_t startMs = 0) {
  std::vector<FrameEvent> out;
  std::uint32_t now = startMs;
  for (std::uint8_t byte : bytes) {
    receiver.push(byte, now);
    now += gapMs;
    for (FrameEvent e = receiver.next(); e != FrameEvent::None; e = receiver.next())
      out.push_back(e);
  }
  return out;
}

Bytes hex(std::initializer_list<int> values) {
  return Bytes(values.begin(), values.end());
}

TEST(BoardCrc, CheckValueIs0x29B1) {
  const char* check = "123456789";
  EXPECT_EQ(board::crc16(reinterpret_cast<const std::uint8_t*>(check), 9), 0x29B1);
}

TEST(BoardCrc, AgreesWithTheLinkCodecOnRandomBytes) {
  std::mt19937 random(7);
  for (int trial = 0; trial < 200; ++trial) {
    Bytes bytes(random() % 1100);
    for (auto& b : bytes) b = static_cast<std::uint8_t>(random());
    EXPECT_EQ(board::crc16(bytes.data(), static_cast<std::uint16_t>(bytes.size())),
              trajlab::crc16(bytes));
  }
}

TEST(BoardFrameReceiver, ReadsTheSpecsExampleFrames) {
  // resources/protocol/trajlab-controller-protocol.md, "Example frames".
  struct Example {
    Bytes bytes;
    std::uint8_t type;
    std::uint16_t sequence;
    std::uint16_t payload;
  };
  const Example examples[] = {
      {hex({0xA5, 0x5A, 0x00, 0x00, 0x05, 0x01, 0x00, 0xCD, 0xC9}), 0x05, 1, 0},
      {hex({0xA5, 0x5A, 0x04, 0x00, 0x0B, 0x00, 0x00, 0xE8, 0x03, 0x00, 0x00, 0xCB, 0x97}), 0x0B, 0,
       4},
      {hex({0xA5, 0x5A, 0x08, 0x00, 0x09, 0x07, 0x00, 0x01, 0x00, 0x00, 0x00, 0x00, 0x10, 0x00,
            0x00, 0xDB, 0x41}),
       0x09, 7, 8},
      {hex({0xA5, 0x5A, 0x10, 0x00, 0x04, 0x02, 0x00, 0x00, 0x00, 0x00, 0x00, 0x02, 0x00,
            0x00, 0x00, 0x03, 0x00, 0xFE, 0xFF, 0x05, 0x00, 0xFC, 0xFF, 0x7E, 0x70}),
       0x04, 2, 16},
  };
  for (const Example& example : examples) {
    FrameReceiver receiver;
    std::vector<FrameEvent> seen;
    for (std::uint8_t byte : example.bytes) {
      receiver.push(byte, 0);
      for (FrameEvent e = receiver.next(); e != FrameEvent::None; e = receiver.next()) {
        seen.push_back(e);
        if (e != FrameEvent::Frame) continue;
        EXPECT_EQ(receiver.type(), example.type);
        EXPECT_EQ(receiver.sequence(), example.sequence);
        ASSERT_EQ(receiver.payloadSize(), example.payload);
        EXPECT_EQ(0, std::memcmp(receiver.payload(), example.bytes.data() + 7, example.payload));
      }
    }
    EXPECT_EQ(seen, std::vector<FrameEvent>{FrameEvent::Frame});
  }
}

TEST(BoardFrameReceiver, SealsFramesAsTheLinkCodecEncodesThem) {
  // The ACK example: sequence 1 accepted, controller frame 7, credit 4096.
  std::uint8_t frame[board::kMaxSentFrame];
  board::writeAck(frame + board::kHeaderSize, 1, 4096);
  const std::uint16_t size = board::sealFrame(frame, board::Type::Ack, 7, board::kAckSize);
  EXPECT_EQ(Bytes(frame, frame + size), hex({0xA5, 0x5A, 0x08, 0x00, 0x09, 0x07, 0x00, 0x01, 0x00,
                                             0x00, 0x00, 0x00, 0x10, 0x00, 0x00, 0xDB, 0x41}));
  board::writeHeartbeat(frame + board::kHeaderSize, 1000);
  EXPECT_EQ(Bytes(frame, frame + board::sealFrame(frame, board::Type::Heartbeat, 0, 4)),
            encodeFrame({MessageType::Heartbeat, 0, encodePayload(Heartbeat{1000})}));
}

TEST(BoardFrameReceiver, SkipsGarbageAndFindsTheFrameAfterIt) {
  FrameReceiver receiver;
  Bytes bytes = hex({0x00, 0xA5, 0x11, 0x5A, 0xA5});  // a lone sync byte is garbage too
  const Bytes start = encodeFrame({MessageType::Start, 9, {}});
  bytes.insert(bytes.end(), start.begin(), start.end());
  const auto seen = events(receiver, bytes);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back(), FrameEvent::Frame);
  EXPECT_EQ(receiver.sequence(), 9);
  for (std::size_t i = 0; i + 1 < seen.size(); ++i) EXPECT_EQ(seen[i], FrameEvent::Garbage);
}

TEST(BoardFrameReceiver, RejectsBadHeadersAtOnce) {
  struct Case {
    Bytes header;
    FrameEvent event;
  };
  const Case cases[] = {
      {hex({0xA5, 0x5A, 0x01, 0x04, 0x04, 0x00, 0x00}), FrameEvent::Oversize},  // 1025 bytes
      {hex({0xA5, 0x5A, 0x00, 0x00, 0x0C, 0x00, 0x00}), FrameEvent::UnknownType},
      {hex({0xA5, 0x5A, 0x00, 0x00, 0x00, 0x00, 0x00}), FrameEvent::UnknownType},
      {hex({0xA5, 0x5A, 0x03, 0x00, 0x0B, 0x00, 0x00}), FrameEvent::BadLength},  // HEARTBEAT 3
      {hex({0xA5, 0x5A, 0x0A, 0x00, 0x04, 0x00, 0x00}), FrameEvent::BadLength},  // TICKS 8 + 2
      {hex({0xA5, 0x5A, 0x08, 0x00, 0x04, 0x00, 0x00}), FrameEvent::BadLength},  // no entry
  };
  for (const Case& c : cases) {
    FrameReceiver receiver;
    const auto seen = events(receiver, c.header);
    ASSERT_FALSE(seen.empty());
    EXPECT_EQ(seen.front(), c.event);
  }
}

TEST(BoardFrameReceiver, RejectsABadCrcAndFindsAFrameBegunInsideIt) {
  // A TICKS frame whose payload holds a whole START frame, its CRC broken: the search resumes
  // after the bad frame's sync and finds the START inside.
  const Bytes inner = encodeFrame({MessageType::Start, 5, {}});
  Ticks ticks{0, {{0, 0}, {0, 0}, {0, 0}}};
  Bytes payload = encodePayload(ticks);
  std::copy(inner.begin(), inner.end(), payload.begin() + 8);
  Bytes outer = encodeFrame({MessageType::Ticks, 4, payload});
  outer.back() ^= 0xFF;
  FrameReceiver receiver;
  std::vector<FrameEvent> seen;
  std::vector<std::pair<int, int>> frames;  // type and sequence of each frame found
  for (std::uint8_t byte : outer) {
    receiver.push(byte, 0);
    for (FrameEvent e = receiver.next(); e != FrameEvent::None; e = receiver.next()) {
      seen.push_back(e);
      if (e == FrameEvent::Frame) frames.push_back({receiver.type(), receiver.sequence()});
    }
  }
  ASSERT_GE(seen.size(), 2u);
  EXPECT_EQ(seen.front(), FrameEvent::BadCrc);
  EXPECT_EQ(frames, (std::vector<std::pair<int, int>>{{0x05, 5}}));
}

TEST(BoardFrameReceiver, HoldsTheLargestFrame) {
  std::vector<std::array<std::int16_t, 2>> pulses(254);
  for (std::size_t k = 0; k < pulses.size(); ++k)
    pulses[k] = {static_cast<std::int16_t>(k), static_cast<std::int16_t>(-k)};
  const Bytes frame = encodeFrame({MessageType::Ticks, 77, encodePayload(Ticks{3, pulses})});
  ASSERT_EQ(frame.size(), board::kMaxFrame);
  FrameReceiver receiver;
  EXPECT_EQ(events(receiver, frame), std::vector<FrameEvent>{FrameEvent::Frame});
  EXPECT_EQ(receiver.payloadSize(), 1024);
  EXPECT_EQ(0, std::memcmp(receiver.payload(), frame.data() + 7, 1024));
}

TEST(BoardFrameReceiver, DropsAFrameSilentForMoreThan50Ms) {
  const Bytes start = encodeFrame({MessageType::Start, 1, {}});
  FrameReceiver receiver;
  // Half a frame, 51 ms of silence, then a whole frame: the half is truncated, the whole read.
  std::vector<FrameEvent> seen = events(receiver, Bytes(start.begin(), start.begin() + 4), 1, 0);
  const auto after = events(receiver, start, 0, 3 + 51);
  seen.insert(seen.end(), after.begin(), after.end());
  EXPECT_EQ(seen, (std::vector<FrameEvent>{FrameEvent::Truncated, FrameEvent::Frame}));
}

TEST(BoardFrameReceiver, KeepsAFrameWhoseBytesCome50MsApart) {
  const Bytes start = encodeFrame({MessageType::Start, 1, {}});
  FrameReceiver receiver;
  EXPECT_EQ(events(receiver, start, 50), std::vector<FrameEvent>{FrameEvent::Frame});
}

}  // namespace
}  // namespace trajlab::board_test
