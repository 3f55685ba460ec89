// Messages: every one round-trips through its payload and a frame; wrong sizes and fields out of
// range are refused with the message and the field named.

#include "link/messages.h"

#include <gtest/gtest.h>

#include <functional>

#include "common/error.h"
#include "link/frame.h"
#include "support/error_of.h"

namespace trajlab {
namespace {

using Bytes = std::vector<std::uint8_t>;

// `message` → payload → frame → bytes → frame → payload → message.
template <class Message, class Decode>
void expectRoundTrip(const Message& message, MessageType type, Decode decode) {
  SCOPED_TRACE(std::string(messageName(type)));
  const Bytes wire = encodeFrame({type, 42, encodePayload(message)});
  FrameDecoder decoder;
  decoder.feed(wire);
  const auto item = decoder.next();
  ASSERT_TRUE(item);
  const Frame& frame = std::get<Frame>(*item);
  EXPECT_EQ(frame.type, type);
  EXPECT_EQ(frame.sequence, 42);
  EXPECT_EQ(decode(frame.payload), message);
}

template <class Decode>
std::string refusal(Decode decode, const Bytes& payload) {
  try {
    decode(payload);
  } catch (const Error& e) {
    return e.what();
  }
  return "accepted";
}

Hello hello() {
  return {1,         1000, 4096, {{{2546.479, 200000, 4000000}, {1591.549, 150000, 3000000}}},
          kModesAll, ""};
}

Config config() {
  return {StreamMode::Knots,
          13,
          KnotSpace::Cartesian,
          -1,
          2,
          500,
          0.25,
          0.294,
          0.362,
          {{{-12, 90000, 900000}, {7, 80000, 800000}}},
          3.5,
          31};
}

TEST(LinkMessages, EveryMessageRoundTrips) {
  expectRoundTrip(hello(), MessageType::Hello, decodeHello);
  expectRoundTrip(config(), MessageType::Config, decodeConfig);
  Knots knots{17, {}};
  for (int k = 0; k < 42; ++k) knots.knots.push_back({0.1 * k, {0.5 - 0.01 * k, -1e-3 * k}});
  expectRoundTrip(knots, MessageType::Knots, decodeKnots);
  Ticks ticks{123456, {}};
  for (int k = 0; k < 254; ++k)
    ticks.pulses.push_back(
        {static_cast<std::int16_t>(k * 129 - 32768), static_cast<std::int16_t>(32767 - k)});
  expectRoundTrip(ticks, MessageType::Ticks, decodeTicks);
  expectRoundTrip(Start{}, MessageType::Start, decodeStart);
  expectRoundTrip(Stop{}, MessageType::Stop, decodeStop);
  expectRoundTrip(Estop{}, MessageType::Estop, decodeEstop);
  expectRoundTrip(Status{ControllerState::Faulted,
                         kFaultUnderrun | kFaultLinkLoss,
                         65535,
                         65533,
                         4000000000u,
                         12,
                         4084,
                         {{-2000000000, 123}}},
                  MessageType::Status, decodeStatus);
  expectRoundTrip(Ack{65534, 4096}, MessageType::Ack, decodeAck);
  expectRoundTrip(Nak{9, NakReason::NoCredit, 3}, MessageType::Nak, decodeNak);
  expectRoundTrip(Heartbeat{0xFFFFFFFFu}, MessageType::Heartbeat, decodeHeartbeat);
}

TEST(LinkMessages, TheLayoutIsLittleEndian) {
  EXPECT_EQ(encodePayload(Ack{0x0102, 0x03040506}), (Bytes{2, 1, 0, 0, 6, 5, 4, 3}));
  const Bytes payload = encodePayload(hello());
  EXPECT_EQ(payload.size(), 44u);
  EXPECT_EQ(Bytes(payload.begin(), payload.begin() + 8), (Bytes{1, 0, 2, 0, 0xE8, 3, 0, 0}));
  EXPECT_EQ(encodePayload(config()).size(), 72u);
  EXPECT_EQ(encodePayload(Status{}).size(), 28u);
}

TEST(LinkMessages, WrongSizesNameTheMessageAndTheField) {
  Bytes payload = encodePayload(hello());
  payload.pop_back();
  EXPECT_EQ(refusal(decodeHello, payload),
            "HELLO: payload of 43 bytes ends inside max_pulse_accel[1] (44 bytes expected)");
  payload.push_back(0);
  payload.push_back(0);
  EXPECT_EQ(refusal(decodeHello, payload),
            "HELLO: payload of 45 bytes, 1 past the last field (44 bytes expected)");
  EXPECT_EQ(refusal(decodeStart, Bytes{1}),
            "START: payload of 1 bytes, 1 past the last field (0 bytes expected)");
  EXPECT_EQ(refusal(decodeHeartbeat, Bytes{1, 2}),
            "HEARTBEAT: payload of 2 bytes ends inside time_ms (4 bytes expected)");
  Bytes ticks = encodePayload(Ticks{0, {{1, 2}, {3, 4}, {5, 6}}});
  ticks.pop_back();
  EXPECT_EQ(refusal(decodeTicks, ticks),
            "TICKS: count = 3 needs 20 payload bytes, the payload has 19");
  ticks[4] = 0;
  EXPECT_EQ(refusal(decodeTicks, ticks), "TICKS: count = 0, a frame holds 1 to 254");
  EXPECT_EQ(refusal(decodeKnots, Bytes{0, 0, 0}),
            "KNOTS: payload of 3 bytes ends inside first (8 bytes expected)");
}

// A HELLO whose values make any plan meaningless or a deadline endless used to be taken: a
// resolution of 1e-300 pulses/rad streamed a run of zero pulses that ended "ok", a buffer of 0
// entries or a timer period of 2^32 - 1 us held the host forever or was refused under a scenario
// key. Each is refused with the HELLO field, the value and the rule.
TEST(LinkMessages, HelloValuesThatMakeAPlanMeaninglessAreRefused) {
  const auto refused = [](const std::function<void(Hello&)>& change) {
    Hello bad = hello();
    change(bad);
    return refusal(decodeHello, encodePayload(bad));
  };
  EXPECT_EQ(refused([](Hello& h) { h.axes[0].pulsesPerRad = 1e-300; }),
            "HELLO: pulses_per_rad[0] = 1e-300, must be from 1 to 1e9 pulses/rad (a pulse from 1 "
            "rad down to 1 nrad)");
  EXPECT_EQ(refused([](Hello& h) { h.axes[1].pulsesPerRad = 1e300; }),
            "HELLO: pulses_per_rad[1] = 1e+300, must be from 1 to 1e9 pulses/rad (a pulse from 1 "
            "rad down to 1 nrad)");
  EXPECT_EQ(refused([](Hello& h) { h.axes[0].pulsesPerRad = -3; }),
            "HELLO: pulses_per_rad[0] = -3, must be from 1 to 1e9 pulses/rad (a pulse from 1 rad "
            "down to 1 nrad)");
  EXPECT_EQ(refused([](Hello& h) { h.bufferCapacity = 0; }),
            "HELLO: buffer_capacity = 0, must be at least 1 entry");
  EXPECT_EQ(refused([](Hello& h) { h.timerPeriodUs = 4294967295u; }),
            "HELLO: timer_period_us = 4294967295, must be from 1 to 1000000 us (at most a second)");
  EXPECT_EQ(refused([](Hello& h) { h.timerPeriodUs = 0; }),
            "HELLO: timer_period_us = 0, must be from 1 to 1000000 us (at most a second)");
  EXPECT_EQ(refused([](Hello& h) { h.axes[1].maxPulseRate = 0; }),
            "HELLO: max_pulse_rate[1] = 0, must be at least 1 pulse/s");
  EXPECT_EQ(refused([](Hello& h) { h.axes[0].maxPulseAccel = 0; }),
            "HELLO: max_pulse_accel[0] = 0, must be at least 1 pulse/s^2 (a safe stop ramps down "
            "at it)");
  // The bounds themselves are values a controller may announce.
  EXPECT_EQ(refused([](Hello& h) {
              h.timerPeriodUs = 1000000;
              h.bufferCapacity = 1;
              h.axes = {{{1, 1, 1}, {1e9, 1, 1}}};
            }),
            "accepted");
}

TEST(LinkMessages, FieldsOutOfRangeAreRefused) {
  Hello badHello = hello();
  badHello.axes[1].pulsesPerRad = 0;
  EXPECT_EQ(refusal(decodeHello, encodePayload(badHello)),
            "HELLO: pulses_per_rad[1] = 0, must be from 1 to 1e9 pulses/rad (a pulse from 1 rad "
            "down to 1 nrad)");
  Bytes payload = encodePayload(hello());
  payload[2] = 3;
  EXPECT_EQ(refusal(decodeHello, payload), "HELLO: axes = 3, versions 1 and 2 have 2");

  payload = encodePayload(config());
  payload[0] = 7;
  EXPECT_EQ(refusal(decodeConfig, payload), "CONFIG: mode = 7 is not 1 (ticks) or 2 (knots)");
  payload[0] = 2;
  payload[1] = 15;
  EXPECT_EQ(refusal(decodeConfig, payload), "CONFIG: method = 15 is not a method code (1 to 14)");
  payload[0] = 1;
  EXPECT_EQ(refusal(decodeConfig, payload), "CONFIG: method = 15 must be 0 in tick mode");
  Config badConfig = config();
  badConfig.blendRatio = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refusal(decodeConfig, encodePayload(badConfig)),
            "CONFIG: blend_ratio = nan is not finite");
  badConfig = config();
  badConfig.alpha = -2;
  EXPECT_EQ(refusal(decodeConfig, encodePayload(badConfig)),
            "CONFIG: alpha = -2 must be 0 or positive");
  badConfig = config();
  badConfig.runLength = 1;
  EXPECT_EQ(refusal(decodeConfig, encodePayload(badConfig)),
            "CONFIG: run_length = 1 must be at least 2 knots");

  payload = encodePayload(Status{});
  payload[0] = 6;
  EXPECT_EQ(refusal(decodeStatus, payload), "STATUS: state = 6 is no state (0 to 5)");
  payload[0] = 0;
  payload[2] = 0x20;
  EXPECT_EQ(refusal(decodeStatus, payload),
            "STATUS: faults = 32 has bits no fault has (known: 31)");
  EXPECT_EQ(refusal(decodeNak, Bytes{0, 0, 9, 0, 0, 0, 0, 0}),
            "NAK: reason = 9 is no reason (1 to 6)");
}

// Version 2's HELLO (60 bytes) carries the modes and the name; version 1's 44 bytes still decode,
// as a controller of both modes with no name (spec, "Versions").
TEST(LinkMessages, HelloVersionTwoCarriesModesAndNameAndVersionOneStillDecodes) {
  Hello two = hello();
  two.protocolVersion = 2;
  two.modes = kModeTicks;
  two.name = "mega2560-ramps";
  const Bytes payload = encodePayload(two);
  ASSERT_EQ(payload.size(), 60u);
  EXPECT_EQ(payload[3], 0x01);
  EXPECT_EQ(std::string(payload.begin() + 44, payload.begin() + 58), "mega2560-ramps");
  EXPECT_EQ(payload[58], 0);
  EXPECT_EQ(payload[59], 0);
  expectRoundTrip(two, MessageType::Hello, decodeHello);
  two.name = "";
  expectRoundTrip(two, MessageType::Hello, decodeHello);

  // Version 1: offset 3 is reserved (ignored), the HELLO ends at 44 bytes.
  Bytes one = encodePayload(hello());
  ASSERT_EQ(one.size(), 44u);
  one[3] = 0x01;
  const Hello read = decodeHello(one);
  EXPECT_EQ(read.protocolVersion, 1);
  EXPECT_EQ(read.modes, kModesAll);
  EXPECT_EQ(read.name, "");
  EXPECT_TRUE(runsMode(read, StreamMode::Knots));
}

TEST(LinkMessages, AHelloOfAnotherVersionOrABadModeOrNameIsRefused) {
  Hello two = hello();
  two.protocolVersion = 2;
  two.name = "ctl";
  Bytes payload = encodePayload(two);
  payload[0] = 3;
  EXPECT_EQ(refusal(decodeHello, payload),
            "HELLO: protocol_version = 3, must be 1 or 2 (the versions TrajLab speaks)");
  payload[0] = 0;
  EXPECT_EQ(refusal(decodeHello, payload),
            "HELLO: protocol_version = 0, must be 1 or 2 (the versions TrajLab speaks)");
  // Each version at its own size only.
  payload[0] = 2;
  EXPECT_EQ(refusal(decodeHello, Bytes(payload.begin(), payload.begin() + 44)),
            "HELLO: payload of 44 bytes ends inside name (60 bytes expected)");
  payload[0] = 1;
  EXPECT_EQ(refusal(decodeHello, payload),
            "HELLO: payload of 60 bytes, 16 past the last field (44 bytes expected)");
  payload[0] = 2;
  for (std::uint8_t modes : {0x00, 0x04, 0x83}) {
    payload[3] = modes;
    EXPECT_EQ(refusal(decodeHello, payload),
              "HELLO: modes = " + typeByteText(modes) +
                  ", must set bit 0x01 (ticks), 0x02 (knots) or both, and no other bit");
  }
  payload[3] = kModeKnots;
  EXPECT_FALSE(runsMode(decodeHello(payload), StreamMode::Ticks));
  payload[44 + 1] = 0x07;
  EXPECT_EQ(
      refusal(decodeHello, payload),
      "HELLO: name[1] = 0x07, must be printable ASCII (0x20 to 0x7E) NUL-padded on the right");
  payload[44 + 1] = 0;  // "c", then NUL, then "l": not padding
  EXPECT_EQ(
      refusal(decodeHello, payload),
      "HELLO: name[2] = 0x6C, must be printable ASCII (0x20 to 0x7E) NUL-padded on the right");
  two.name = "a-name-of-seventeen";
  EXPECT_EQ(errorOf([&] { encodePayload(two); }),
            "HELLO: name \"a-name-of-seventeen\" has 19 characters, at most 16");
  EXPECT_EQ(modesText(kModeTicks), "ticks");
  EXPECT_EQ(modesText(kModesAll), "ticks, knots");
}

// Knot mode's CONFIG fields have the planner's ranges (spec, CONFIG): a block size of 0, a blend
// ratio outside (0, 0.5], an alpha beyond 10^6 rad/s^2 or a Cartesian link outside (0, 10] m
// used to reach the planner (or the IK) and come back in its words; tick mode ignores them.
TEST(LinkMessages, KnotModeConfigFieldsHaveThePlannersRanges) {
  const auto refused = [](const std::function<void(Config&)>& change) {
    Config bad = config();
    change(bad);
    return refusal(decodeConfig, encodePayload(bad));
  };
  EXPECT_EQ(refused([](Config& c) { c.blockSize = 0; }),
            "CONFIG: block_size = 0, must be from 1 to 65535 knots in knot mode");
  EXPECT_EQ(refused([](Config& c) { c.blendRatio = 0; }),
            "CONFIG: blend_ratio = 0, must be above 0 and at most 0.5 in knot mode");
  EXPECT_EQ(refused([](Config& c) { c.blendRatio = 0.6; }),
            "CONFIG: blend_ratio = 0.6, must be above 0 and at most 0.5 in knot mode");
  EXPECT_EQ(refused([](Config& c) { c.alpha = 2e6; }),
            "CONFIG: alpha = 2e+06, must be at most 1e+06 rad/s^2 in knot mode");
  EXPECT_EQ(refused([](Config& c) { c.l2 = 0; }),
            "CONFIG: l2 = 0, must be above 0 and at most 10 m in Cartesian knot mode");
  EXPECT_EQ(refused([](Config& c) { c.l1 = 11; }),
            "CONFIG: l1 = 11, must be above 0 and at most 10 m in Cartesian knot mode");
  // The bounds are values a host may send; joint space ignores the links, tick mode all of it.
  EXPECT_EQ(refused([](Config& c) {
              c.blockSize = 65535;
              c.blendRatio = 0.5;
              c.alpha = 1e6;
              c.l1 = 10;
            }),
            "accepted");
  EXPECT_EQ(refused([](Config& c) {
              c.space = KnotSpace::Joint;
              c.l1 = c.l2 = 0;
            }),
            "accepted");
  EXPECT_EQ(refused([](Config& c) {
              c.mode = StreamMode::Ticks;
              c.method = 0;
              c.blockSize = 0;
              c.blendRatio = 0;
              c.l1 = c.l2 = 0;
            }),
            "accepted");
}

// The field names of entries are made only on a refusal (FieldName): they still name the entry
// and the axis.
TEST(LinkMessages, AnEntrysRefusalNamesTheEntryAndTheAxis) {
  Knots knots{4, {{0.5, {1, 2}}, {1.0, {3, std::numeric_limits<double>::infinity()}}}};
  EXPECT_EQ(refusal(decodeKnots, encodePayload(knots)),
            "KNOTS: position[1][1] = inf is not finite");
  knots.knots[1].position[1] = 4;
  knots.knots[0].time = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refusal(decodeKnots, encodePayload(knots)), "KNOTS: time[0] = nan is not finite");
}

TEST(LinkMessages, EncodeRefusesBatchesAFrameCannotHold) {
  EXPECT_EQ(refusal(
                [](const Bytes&) {
                  return encodePayload(Ticks{0, {}});
                },
                {}),
            "TICKS: 0 entries, a frame holds 1 to 254");
  EXPECT_EQ(refusal(
                [](const Bytes&) {
                  return encodePayload(Knots{0, std::vector<Knot>(43)});
                },
                {}),
            "KNOTS: 43 entries, a frame holds 1 to 42");
}

}  // namespace
}  // namespace trajlab
