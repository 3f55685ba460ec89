// The checks a firmware author makes with a host of their own (test_host.h, on core/link's codec
// only) against TrajLab's firmware on the simulated board: its HELLO, out-of-sequence frames, a
// bad CRC, frames beyond the credit, a repeated CONFIG, and an underrun ramping down on the pins.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "avr_sim_process.h"
#include "board_checks.h"
#include "test_host.h"

namespace trajlab {
namespace {

using json = nlohmann::json;
using Entries = std::vector<std::array<std::int16_t, kAxes>>;

const std::string kFirmware = builtProgram("firmware/trajlab-mega2560.elf");

// `count` entries from run index `first` of a run that speeds up by a pulse a period to 10 (axis
// 0 positive, axis 1 negative) and stays there: within any axis' limits of 10 kHz or more.
Entries rampEntries(std::uint32_t first, std::uint32_t count) {
  Entries entries;
  for (std::uint32_t k = first; k < first + count; ++k) {
    const auto p = static_cast<std::int16_t>(std::min<std::uint32_t>(k + 1, 10));
    entries.push_back({p, static_cast<std::int16_t>(-p)});
  }
  return entries;
}

std::vector<std::uint8_t> ticks(std::uint32_t first, std::uint32_t count) {
  return encodePayload(Ticks{first, rampEntries(first, count)});
}

// A session opened: HELLO read, CONFIG at `sequence` acknowledged.
Hello openSession(TestHost& host, std::uint32_t runLength, std::uint16_t sequence = 0) {
  EXPECT_TRUE(host.port().isOpen());
  const Hello hello = host.hello().value_or(Hello{});
  EXPECT_GE(hello.axes[0].maxPulseRate, 10000u);
  EXPECT_GE(hello.axes[1].maxPulseRate, 10000u);
  host.send(MessageType::Config, sequence, encodePayload(TestHost::tickConfig(hello, runLength)));
  const std::optional<Frame> answer = host.nextAnswer();
  EXPECT_TRUE(answer && answer->type == MessageType::Ack);
  if (answer) {
    EXPECT_EQ(decodeAck(answer->payload).sequence, sequence);
  }
  return hello;
}

TEST(BoardHost, TheHelloIsTheBoardsTickOnlyVersionTwo) {
  AvrSimProcess sim(kFirmware);
  TestHost host(sim.device());
  const std::optional<Hello> hello = host.hello();
  ASSERT_TRUE(hello);
  EXPECT_EQ(hello->protocolVersion, 2);
  EXPECT_EQ(hello->modes, kModeTicks);
  EXPECT_EQ(hello->name, "mega2560-ramps");
  EXPECT_EQ(hello->timerPeriodUs, 1000u);
  EXPECT_GE(hello->bufferCapacity, 254u);
}

TEST(BoardHost, AFrameOutOfSequenceIsRefusedNamingTheNumberExpected) {
  AvrSimProcess sim(kFirmware);
  TestHost host(sim.device());
  openSession(host, 1000);
  host.send(MessageType::Ticks, 3, ticks(0, 10));
  std::optional<Frame> answer = host.nextAnswer();
  ASSERT_TRUE(answer);
  ASSERT_EQ(answer->type, MessageType::Nak);
  const Nak nak = decodeNak(answer->payload);
  EXPECT_EQ(nak.reason, NakReason::OutOfSequence);
  EXPECT_EQ(nak.sequence, 1);
  // The one expected is then accepted.
  host.send(MessageType::Ticks, 1, ticks(0, 10));
  answer = host.nextAnswer();
  ASSERT_TRUE(answer && answer->type == MessageType::Ack);
  EXPECT_EQ(decodeAck(answer->payload).sequence, 1);
}

// A host may send within the credit and the window without waiting (spec, flow control): four
// full TICKS frames back to back (4 KB, 83 ms of the line at full rate) are all accepted.
TEST(BoardHost, FramesBackToBackAtTheLinesFullRateAreAllAccepted) {
  AvrSimProcess sim(kFirmware);
  TestHost host(sim.device());
  const Hello hello = openSession(host, 2000);
  ASSERT_GE(hello.bufferCapacity, 4 * kMaxTicksPerFrame);
  for (std::uint16_t k = 0; k < 4; ++k)
    host.send(MessageType::Ticks, static_cast<std::uint16_t>(k + 1),
              ticks(k * kMaxTicksPerFrame, kMaxTicksPerFrame));
  // The board's STATUS (every 100 ms) until it has accepted them all, or says it never will.
  std::optional<Status> status;
  for (int reports = 0; reports < 20; ++reports) {
    const std::optional<Frame> frame = host.next(MessageType::Status);
    ASSERT_TRUE(frame);
    status = decodeStatus(frame->payload);
    if (status->lastAccepted == 4) break;
  }
  EXPECT_EQ(status->lastAccepted, 4);
  EXPECT_EQ(status->bufferFill, 4 * kMaxTicksPerFrame);
}

TEST(BoardHost, AFrameWithABadCrcIsIgnored) {
  AvrSimProcess sim(kFirmware);
  TestHost host(sim.device());
  const Hello hello = openSession(host, 1000);
  host.send(MessageType::Ticks, 1, ticks(0, 20), true);
  host.send(MessageType::Ticks, 1, ticks(0, 10));
  // The first answer is the good frame's: the bad one was never taken (nor NAKed as a frame 2).
  const std::optional<Frame> answer = host.nextAnswer();
  ASSERT_TRUE(answer && answer->type == MessageType::Ack);
  const Ack ack = decodeAck(answer->payload);
  EXPECT_EQ(ack.sequence, 1);
  EXPECT_EQ(ack.credit, hello.bufferCapacity - 10);
}

TEST(BoardHost, AFrameBeyondTheCreditIsRefused) {
  AvrSimProcess sim(kFirmware);
  TestHost host(sim.device());
  const Hello hello = openSession(host, 60000);
  // Fill the buffer to less than a frame's room, then send a whole frame.
  std::uint32_t sent = 0;
  std::uint16_t sequence = 1;
  std::uint32_t credit = hello.bufferCapacity;
  while (credit >= kMaxTicksPerFrame) {
    host.send(MessageType::Ticks, sequence, ticks(sent, kMaxTicksPerFrame));
    const std::optional<Frame> answer = host.nextAnswer();
    ASSERT_TRUE(answer && answer->type == MessageType::Ack);
    credit = decodeAck(answer->payload).credit;
    sent += kMaxTicksPerFrame;
    ++sequence;
  }
  host.send(MessageType::Ticks, sequence, ticks(sent, credit + 1));
  const std::optional<Frame> answer = host.nextAnswer();
  ASSERT_TRUE(answer && answer->type == MessageType::Nak);
  const Nak nak = decodeNak(answer->payload);
  EXPECT_EQ(nak.reason, NakReason::NoCredit);
  EXPECT_EQ(nak.sequence, sequence);
  EXPECT_EQ(nak.credit, credit);
}

TEST(BoardHost, ARepeatedConfigIsAResendAndALaterOneANewSession) {
  AvrSimProcess sim(kFirmware);
  TestHost host(sim.device());
  const Hello hello = openSession(host, 1000);
  // The same CONFIG again, nothing accepted since: acknowledged again, the session unchanged.
  host.send(MessageType::Config, 0, encodePayload(TestHost::tickConfig(hello, 1000)));
  std::optional<Frame> answer = host.nextAnswer();
  ASSERT_TRUE(answer && answer->type == MessageType::Ack);
  EXPECT_EQ(decodeAck(answer->payload).sequence, 0);
  host.send(MessageType::Ticks, 1, ticks(0, 10));
  answer = host.nextAnswer();
  ASSERT_TRUE(answer && answer->type == MessageType::Ack);
  EXPECT_EQ(decodeAck(answer->payload).credit, hello.bufferCapacity - 10);
  // A CONFIG after entries were accepted opens a new session at its number, the buffer empty.
  host.send(MessageType::Config, 40, encodePayload(TestHost::tickConfig(hello, 500)));
  answer = host.nextAnswer();
  ASSERT_TRUE(answer && answer->type == MessageType::Ack);
  EXPECT_EQ(decodeAck(answer->payload).sequence, 40);
  EXPECT_EQ(decodeAck(answer->payload).credit, hello.bufferCapacity);
  host.send(MessageType::Ticks, 41, ticks(0, 10));
  answer = host.nextAnswer();
  ASSERT_TRUE(answer && answer->type == MessageType::Ack);
  EXPECT_EQ(decodeAck(answer->payload).sequence, 41);
}

// 300 entries of a 2000-entry run, then nothing but HEARTBEATs: the buffer runs dry at speed, the
// board ramps down (fault Underrun) and the pins show the entries, then the ramp.
TEST(BoardHost, AnUnderrunRampsDownOnThePinsAndFaults) {
  AvrSimProcess sim(kFirmware);
  {
    TestHost host(sim.device());
    openSession(host, 2000);
    std::uint16_t sequence = 1;
    for (std::uint32_t first = 0; first < 300; first += 100) {
      host.send(MessageType::Ticks, sequence, ticks(first, 100));
      const std::optional<Frame> answer = host.nextAnswer();
      ASSERT_TRUE(answer && answer->type == MessageType::Ack);
      ++sequence;
    }
    host.send(MessageType::Start, sequence, {});
    std::optional<Status> status;
    for (int frames = 0; frames < 10000; ++frames) {
      host.send(MessageType::Heartbeat, sequence, encodePayload(Heartbeat{0}));
      const std::optional<Frame> frame = host.next(MessageType::Status);
      ASSERT_TRUE(frame);
      status = decodeStatus(frame->payload);
      if (status->state == ControllerState::Faulted) break;
    }
    ASSERT_TRUE(status);
    EXPECT_EQ(status->state, ControllerState::Faulted);
    EXPECT_EQ(status->faults & kFaultUnderrun, kFaultUnderrun);
    EXPECT_EQ(status->executedTicks, 300u);
  }
  EXPECT_TRUE(sim.waitForEnd()) << sim.err();
  const json board = sim.report();
  // The entries' pulses on the pins, then the ramp from 10 pulses a period.
  const Entries executed = rampEntries(0, 300);
  std::array<std::int64_t, 2> planned{};
  for (const auto& entry : executed)
    for (std::size_t a = 0; a < kAxes; ++a) planned[a] += entry[a];
  EXPECT_EQ(board["matched_pulses"], json(planned)) << board.dump();
  EXPECT_EQ(board["stop"]["from_pulses"], json::array({10, -10})) << board.dump();
  expectSoundPins(board);
  expectRampWithinDeceleration(board);
}

}  // namespace
}  // namespace trajlab
