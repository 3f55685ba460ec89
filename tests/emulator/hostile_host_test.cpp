// trajlab-ctl-sim against hosts that misbehave: one that sends garbage, one that leaves a frame
// half-sent, one that floods it and never reads. Each time the emulator stays up with its memory
// flat, and the next host streams the paper example exactly.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "emulator_process.h"
#include "link/frame.h"
#include "link/messages.h"
#include "support/cli_run.h"
#include "transport/link_open.h"

namespace trajlab {
namespace {

using json = nlohmann::json;

// The memory the emulator may gain over a hostile host [KiB].
constexpr long kFlatKiB = 4096;
// Under AddressSanitizer freed memory waits in its quarantine (256 MB by default), so resident
// memory says nothing about growth there: the normal tree measures it, the sanitizer tree checks
// the memory accesses.
#ifdef __SANITIZE_ADDRESS__
constexpr bool kMemorySaysGrowth = false;
#else
constexpr bool kMemorySaysGrowth = true;
#endif

class HostileHost : public ::testing::Test {
 protected:
  // A good host: the paper example streamed in fast mode, ending exactly; then the emulator has
  // seen it go (one host at a time: the next host finds it free).
  void expectAGoodHostStreams() {
    const long before = linksLost();
    const CliResult r = runCoreCli({"stream", kPaper, "--to", emulator_.where(), "--json"});
    ASSERT_EQ(r.code, 0) << r.err << emulator_.log();
    const json report = json::parse(r.out);
    EXPECT_EQ(report["expected_pulses"], report["controller_pulses"]);
    waitForLinkEnd(before);
  }

  // Waits until more than `before` links have ended (at most the hang deadline).
  void waitForLinkEnd(long before) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(kHangMs);
    while (linksLost() == before && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_GT(linksLost(), before) << emulator_.log();
  }

  // The emulator's memory once a first host has streamed (its buffers at their working size).
  void SetUp() override {
    expectAGoodHostStreams();
    baseline_ = emulator_.rssKiB();
    ASSERT_GT(baseline_, 0);
    linksLost_ = linksLost();
  }

  // Links the emulator has seen end.
  long linksLost() {
    long count = 0;
    const std::string& log = emulator_.log();
    for (size_t at = log.find("link lost: "); at != std::string::npos;
         at = log.find("link lost: ", at + 1))
      ++count;
    return count;
  }

  // After the hostile host: the emulator saw it go, is alive with its memory flat, and serves
  // the next host.
  void TearDown() override {
    waitForLinkEnd(linksLost_);
    ASSERT_TRUE(emulator_.running()) << emulator_.log();
    if (kMemorySaysGrowth) {
      EXPECT_LT(emulator_.rssKiB() - baseline_, kFlatKiB) << "baseline " << baseline_ << " KiB";
    }
    expectAGoodHostStreams();
  }

  EmulatorProcess emulator_{{"--listen", "tcp://127.0.0.1:0", "--fast"}, "listening on "};
  long baseline_ = 0;
  long linksLost_ = 0;  // links ended before the hostile host came
};

std::vector<std::uint8_t> heartbeat(std::uint16_t sequence) {
  return encodeFrame({MessageType::Heartbeat, sequence, encodePayload(Heartbeat{})});
}

TEST_F(HostileHost, EightMegabytesOfGarbageAreRejectedAndForgotten) {
  const auto link = openLink(emulator_.where(), kHangMs);
  std::mt19937 random(12);
  std::vector<std::uint8_t> chunk(64 * 1024);
  for (int i = 0; i < 128; ++i) {
    for (std::uint8_t& b : chunk) b = static_cast<std::uint8_t>(random());
    link->write(chunk);
    link->read(0);  // the NAKs it answers
  }
  EXPECT_TRUE(emulator_.waitForLog("the rest is counted, not logged", kHangMs)) << emulator_.log();
  link->close();
}

// The types of the frames that arrive on `link` within `ms` [ms].
std::vector<MessageType> framesWithin(ByteLink& link, int ms) {
  FrameDecoder decoder;
  std::vector<MessageType> types;
  for (int waited = 0; waited < ms; waited += 20) {
    decoder.feed(link.read(20));
    while (std::optional<DecodedItem> item = decoder.next())
      if (const Frame* f = std::get_if<Frame>(&*item)) types.push_back(f->type);
  }
  return types;
}

bool holds(const std::vector<MessageType>& types, MessageType type) {
  return std::find(types.begin(), types.end(), type) != types.end();
}

TEST_F(HostileHost, AFrameLeftHalfSentIsDroppedAndTheNextOneAnswered) {
  const auto link = openLink(emulator_.where(), kHangMs);
  EXPECT_TRUE(holds(framesWithin(*link, 200), MessageType::Hello));  // the greeting
  const std::vector<std::uint8_t> frame = heartbeat(0);
  link->write(std::span(frame).first(5));
  EXPECT_TRUE(emulator_.waitForLog("truncated", kHangMs)) << emulator_.log();
  // A host not in a session that sends HEARTBEAT is told who the controller is: HELLO.
  link->write(frame);
  EXPECT_TRUE(holds(framesWithin(*link, 500), MessageType::Hello)) << emulator_.log();
  link->close();
}

TEST_F(HostileHost, AFloodThatNeverReadsIsCutOffAtTheUnsentLimit) {
  // HEARTBEATs as fast as the link takes them, each answered with a HELLO nobody reads.
  const auto link = openLink(emulator_.where(), kHangMs);
  std::vector<std::uint8_t> burst;
  for (std::uint16_t s = 0; s < 4096; ++s) {
    const std::vector<std::uint8_t> f = heartbeat(s);
    burst.insert(burst.end(), f.begin(), f.end());
  }
  // Whichever side's unsent limit is reached first ends the link: the emulator's (its HELLOs
  // unread) or this host's (its HEARTBEATs unread while the emulator is held back by TCP).
  std::string ended;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(kHangMs);
  while (ended.empty() && std::chrono::steady_clock::now() < until) {
    try {
      link->write(burst);
    } catch (const LinkClosed& e) {
      ended = e.what();
    }
  }
  EXPECT_NE(ended.find("closed"), std::string::npos) << ended;
  EXPECT_TRUE(emulator_.waitForLog("has not read", kHangMs) ||
              ended.find("has not read") != std::string::npos)
      << ended << "\n"
      << emulator_.log();
  link->close();
}

}  // namespace
}  // namespace trajlab
