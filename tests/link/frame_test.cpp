// Frames: the wire bytes, every malformed kind rejected with its message, resynchronisation,
// arbitrary chunking and a seeded fuzz.

#include "link/frame.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "common/error.h"
#include "link/crc16.h"
#include "link/messages.h"

namespace trajlab {
namespace {

using Bytes = std::vector<std::uint8_t>;

Frame heartbeat(std::uint16_t sequence) {
  return {MessageType::Heartbeat, sequence, {1, 2, 3, 4}};
}

Bytes concat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& part : parts) out.insert(out.end(), part.begin(), part.end());
  return out;
}

// Everything the decoder yields for `bytes` fed at once, then flushed.
std::vector<DecodedItem> decodeAll(const Bytes& bytes) {
  FrameDecoder decoder;
  decoder.feed(bytes);
  std::vector<DecodedItem> items;
  while (auto item = decoder.next()) items.push_back(*item);
  if (auto rest = decoder.flush()) items.push_back(*rest);
  return items;
}

// A header with the given length and type byte, and `extra` bytes after it.
Bytes header(std::uint16_t length, std::uint8_t type, std::size_t extra = 0) {
  Bytes out{kSync0,
            kSync1,
            static_cast<std::uint8_t>(length & 0xFF),
            static_cast<std::uint8_t>(length >> 8),
            type,
            7,
            0};
  out.resize(out.size() + extra, 0x11);
  return out;
}

TEST(LinkFrame, EncodesTheWireLayout) {
  const Bytes bytes = encodeFrame(heartbeat(0x0102));
  const Bytes expectedHead{0xA5, 0x5A, 4, 0, 0x0B, 0x02, 0x01, 1, 2, 3, 4};
  ASSERT_EQ(bytes.size(), 13u);
  EXPECT_EQ(Bytes(bytes.begin(), bytes.begin() + 11), expectedHead);
  const std::uint16_t crc = crc16(std::span(bytes).subspan(2, 9));
  EXPECT_EQ(bytes[11], crc & 0xFF);
  EXPECT_EQ(bytes[12], crc >> 8);
  EXPECT_EQ(kMaxFrameSize, 1033u);
}

// The example frames of the spec, byte for byte (a firmware writer's test vectors).
TEST(LinkFrame, TheSpecsExampleFramesAreTheseBytes) {
  EXPECT_EQ(encodeFrame({MessageType::Start, 1, encodePayload(Start{})}),
            (Bytes{0xA5, 0x5A, 0x00, 0x00, 0x05, 0x01, 0x00, 0xCD, 0xC9}));
  EXPECT_EQ(encodeFrame({MessageType::Heartbeat, 0, encodePayload(Heartbeat{1000})}),
            (Bytes{0xA5, 0x5A, 0x04, 0x00, 0x0B, 0x00, 0x00, 0xE8, 0x03, 0x00, 0x00, 0xCB, 0x97}));
  EXPECT_EQ(encodeFrame({MessageType::Ack, 7, encodePayload(Ack{1, 4096})}),
            (Bytes{0xA5, 0x5A, 0x08, 0x00, 0x09, 0x07, 0x00, 0x01, 0x00, 0x00, 0x00, 0x00, 0x10,
                   0x00, 0x00, 0xDB, 0x41}));
  EXPECT_EQ(encodeFrame({MessageType::Ticks, 2, encodePayload(Ticks{0, {{3, -2}, {5, -4}}})}),
            (Bytes{0xA5, 0x5A, 0x10, 0x00, 0x04, 0x02, 0x00, 0x00, 0x00, 0x00, 0x00, 0x02, 0x00,
                   0x00, 0x00, 0x03, 0x00, 0xFE, 0xFF, 0x05, 0x00, 0xFC, 0xFF, 0x7E, 0x70}));
  // HELLO, version 2, of trajlab-ctl-sim's default hardware.
  const AxisInfo axis{200000 / (2 * M_PI), 240000, 32000000};
  const Hello hello{2, 1000, 4096, {axis, axis}, kModesAll, "trajlab-ctl-sim"};
  const Bytes axisBytes{0x95, 0x05, 0x86, 0x45, 0xBF, 0x15, 0xDF, 0x40,
                        0x80, 0xA9, 0x03, 0x00, 0x00, 0x48, 0xE8, 0x01};
  Bytes expected{0xA5, 0x5A, 0x3C, 0x00, 0x01, 0x00, 0x00, 0x02, 0x00, 0x02,
                 0x03, 0xE8, 0x03, 0x00, 0x00, 0x00, 0x10, 0x00, 0x00};
  for (int i = 0; i < 2; ++i) expected.insert(expected.end(), axisBytes.begin(), axisBytes.end());
  for (char c : std::string("trajlab-ctl-sim")) expected.push_back(static_cast<std::uint8_t>(c));
  expected.insert(expected.end(), {0x00, 0x0B, 0x48});
  EXPECT_EQ(encodeFrame({MessageType::Hello, 0, encodePayload(hello)}), expected);
}

// The frame layer passes a HELLO of 44 bytes (version 1) or 60 (version 2), no other size.
TEST(LinkFrame, AHelloIsFortyFourOrSixtyBytes) {
  for (std::size_t size : {44u, 60u}) {
    const auto items = decodeAll(encodeFrame({MessageType::Hello, 0, Bytes(size)}));
    ASSERT_EQ(items.size(), 1u);
    EXPECT_TRUE(std::holds_alternative<Frame>(items[0])) << size;
  }
  try {
    encodeFrame({MessageType::Hello, 0, Bytes(76)});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "HELLO: payload of 76 bytes is not a payload size HELLO allows (44 or 60 bytes)");
  }
}

TEST(LinkFrame, EncodeRefusesAPayloadItsTypeDoesNotAllow) {
  try {
    encodeFrame({MessageType::Ticks, 0, Bytes(3)});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "TICKS: payload of 3 bytes is not a payload size TICKS allows (8 + 4·k bytes, "
                 "k ≥ 1)");
  }
}

TEST(LinkFrame, RoundTripsFramesBackToBack) {
  const Frame start{MessageType::Start, 65535, {}};
  const auto items = decodeAll(concat({encodeFrame(heartbeat(1)), encodeFrame(start)}));
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(std::get<Frame>(items[0]), heartbeat(1));
  EXPECT_EQ(std::get<Frame>(items[1]), start);
}

struct MalformedCase {
  const char* name;
  Bytes bytes;
  FrameFault fault;
  std::string message;
};

// Each malformed kind, then a good frame: rejected with its message, the good one found.
TEST(LinkFrame, RejectsEveryMalformedKindAndResynchronises) {
  Bytes badCrc = encodeFrame(heartbeat(5));
  badCrc[8] ^= 0xFF;
  const std::uint16_t given = static_cast<std::uint16_t>(badCrc[11] | (badCrc[12] << 8));
  char crcText[64];
  std::snprintf(crcText, sizeof crcText,
                "bad CRC: HEARTBEAT frame says 0x%04X, its bytes give 0x%04X", given,
                crc16(std::span(badCrc).subspan(2, 9)));
  const std::vector<MalformedCase> cases{
      {"bad CRC", badCrc, FrameFault::BadCrc, crcText},
      {"bad length", header(5, 0x0B, 7), FrameFault::BadLength,
       "bad length: 5 bytes is not a payload size HEARTBEAT allows (4 bytes)"},
      {"bad entry length", header(10, 0x04, 12), FrameFault::BadLength,
       "bad length: 10 bytes is not a payload size TICKS allows (8 + 4·k bytes, k ≥ 1)"},
      {"oversize", header(1025, 0x04, 4), FrameFault::Oversize,
       "oversize: length 1025 exceeds the largest payload, 1024 bytes"},
      {"unknown type", header(4, 0x3F, 6), FrameFault::UnknownType,
       "unknown type: 0x3F is no message's"},
      {"garbage", Bytes{0x00, 0xA5, 0x13, 0x5A, 0xFF}, FrameFault::GarbageBeforeSync,
       "garbage before sync: 5 bytes that belong to no frame"},
  };
  for (const MalformedCase& c : cases) {
    SCOPED_TRACE(c.name);
    const auto items = decodeAll(concat({c.bytes, encodeFrame(heartbeat(9))}));
    ASSERT_EQ(items.size(), 2u);
    const auto& bad = std::get<MalformedFrame>(items[0]);
    EXPECT_EQ(bad.fault, c.fault);
    EXPECT_EQ(bad.message, c.message);
    EXPECT_EQ(std::get<Frame>(items[1]), heartbeat(9));
  }
}

TEST(LinkFrame, ReportsATruncatedFrameAtTheEndAndAGoodOneInsideIt) {
  const Bytes good = encodeFrame(heartbeat(3));
  auto items = decodeAll(Bytes(good.begin(), good.begin() + 9));
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(std::get<MalformedFrame>(items[0]),
            (MalformedFrame{FrameFault::Truncated, 9,
                            "truncated: the input ended 9 bytes into a frame"}));

  // A frame cut short by the next: the cut one fails its CRC, the next is found inside it.
  const Frame ticks{MessageType::Ticks, 4, Bytes(12, 0)};
  const Bytes cut = encodeFrame(ticks);
  items = decodeAll(concat({Bytes(cut.begin(), cut.begin() + 10), good, good}));
  ASSERT_EQ(items.size(), 3u);
  EXPECT_EQ(std::get<MalformedFrame>(items[0]).fault, FrameFault::BadCrc);
  EXPECT_EQ(std::get<Frame>(items[1]), heartbeat(3));
  EXPECT_EQ(std::get<Frame>(items[2]), heartbeat(3));
}

TEST(LinkFrame, FlushReportsStrayBytesAsGarbage) {
  const auto items = decodeAll(Bytes{1, 2, 0xA5});
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(std::get<MalformedFrame>(items[0]),
            (MalformedFrame{FrameFault::GarbageBeforeSync, 3,
                            "garbage before sync: 3 bytes that belong to no frame"}));
}

// A stream of frames of every size, fed in random chunks (seeded), gives the same frames.
TEST(LinkFrame, DecodesAcrossArbitraryChunkBoundaries) {
  std::mt19937 random(20240610);
  std::vector<Frame> frames;
  Bytes stream;
  for (std::uint16_t i = 0; i < 300; ++i) {
    Frame frame = i % 3 == 0 ? Frame{MessageType::Ticks, i, Bytes(8 + 4 * (1 + random() % 254))}
                             : heartbeat(i);
    for (auto& byte : frame.payload) byte = static_cast<std::uint8_t>(random());
    const Bytes bytes = encodeFrame(frame);
    stream.insert(stream.end(), bytes.begin(), bytes.end());
    frames.push_back(std::move(frame));
  }
  for (int run = 0; run < 20; ++run) {
    FrameDecoder decoder;
    std::vector<Frame> got;
    for (std::size_t at = 0; at < stream.size();) {
      const std::size_t chunk = std::min<std::size_t>(stream.size() - at, random() % 64);
      decoder.feed(std::span(stream).subspan(at, chunk));
      at += chunk;
      while (auto item = decoder.next()) got.push_back(std::get<Frame>(*item));
    }
    EXPECT_FALSE(decoder.flush());
    EXPECT_EQ(got, frames);
  }
}

// Random and mutated inputs: no crash, and every frame yielded is one whose CRC holds (it encodes
// back to the very bytes it came from).
TEST(LinkFrame, FuzzNeverYieldsAFrameWithABadCrc) {
  std::mt19937 random(7);
  const Bytes good =
      concat({encodeFrame(heartbeat(1)), encodeFrame({MessageType::Ticks, 2, Bytes(16, 0x5A)}),
              encodeFrame({MessageType::Start, 3, {}})});
  std::size_t frames = 0;
  for (int run = 0; run < 4000; ++run) {
    Bytes input;
    if (run % 2 == 0) {
      input.resize(random() % 200);
      for (auto& byte : input)
        byte = static_cast<std::uint8_t>(random() % 4 == 0 ? 0xA5 : random());
    } else {
      input = good;
      for (unsigned flips = 1 + random() % 4; flips > 0; --flips)
        input[random() % input.size()] ^= static_cast<std::uint8_t>(1u << (random() % 8));
      if (random() % 4 == 0) input.erase(input.begin() + random() % input.size());
    }
    FrameDecoder decoder;
    for (std::size_t at = 0; at < input.size();) {
      const std::size_t chunk = std::min<std::size_t>(input.size() - at, 1 + random() % 16);
      decoder.feed(std::span(input).subspan(at, chunk));
      at += chunk;
      while (auto item = decoder.next()) {
        if (const Frame* frame = std::get_if<Frame>(&*item)) {
          const Bytes bytes = encodeFrame(*frame);
          EXPECT_NE(std::search(input.begin(), input.end(), bytes.begin(), bytes.end()),
                    input.end());
          ++frames;
        }
      }
    }
    decoder.flush();
  }
  EXPECT_GT(frames, 1000u);
}

}  // namespace
}  // namespace trajlab
