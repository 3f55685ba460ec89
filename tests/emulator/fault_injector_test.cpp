// The emulator's injected faults are a function of the seed and the frames: the same seed gave
// different drop and corrupt counts from run to run, since one generator was drawn from by both
// directions in whatever order the timing interleaved them, so a failing run could not be
// replayed. Now the same frames meet the same fates however they interleave, and a resent frame
// (the same bytes again) meets a fate of its own.

#include "emulator/fault_injector.h"

#include <gtest/gtest.h>

#include "link/frame.h"
#include "link/messages.h"

namespace trajlab {
namespace {

using Bytes = std::vector<std::uint8_t>;
using Fate = std::optional<Bytes>;

// Host frames (TICKS) and controller frames (ACK), each different.
std::vector<Bytes> hostFrames() {
  std::vector<Bytes> frames;
  for (std::uint16_t s = 0; s < 200; ++s)
    frames.push_back(encodeFrame(
        {MessageType::Ticks, s, encodePayload(Ticks{s, {{static_cast<std::int16_t>(s), 1}}})}));
  return frames;
}
std::vector<Bytes> controllerFrames() {
  std::vector<Bytes> frames;
  for (std::uint16_t s = 0; s < 200; ++s)
    frames.push_back(encodeFrame({MessageType::Ack, s, encodePayload(Ack{s, 4096u - s})}));
  return frames;
}

FaultSettings lossy(std::uint64_t seed) {
  FaultSettings settings;
  settings.drop = 0.2;
  settings.corrupt = 0.2;
  settings.seed = seed;
  return settings;
}

TEST(FaultInjector, TheSameSeedGivesTheSameFaultsHoweverTheDirectionsInterleave) {
  const std::vector<Bytes> toController = hostFrames(), toHost = controllerFrames();
  // One run: every host frame, then every controller frame.
  FaultInjector first(lossy(11));
  std::vector<Fate> firstHost, firstController;
  for (const Bytes& f : toController)
    firstHost.push_back(first.pass(FrameDirection::ToController, f));
  for (const Bytes& f : toHost) firstController.push_back(first.pass(FrameDirection::ToHost, f));
  // Another: the two directions alternating, the controller's first.
  FaultInjector second(lossy(11));
  std::vector<Fate> secondHost, secondController;
  for (std::size_t i = 0; i < toHost.size(); ++i) {
    secondController.push_back(second.pass(FrameDirection::ToHost, toHost[i]));
    secondHost.push_back(second.pass(FrameDirection::ToController, toController[i]));
  }
  EXPECT_EQ(firstHost, secondHost);
  EXPECT_EQ(firstController, secondController);
  EXPECT_EQ(first.drops(), second.drops());
  EXPECT_EQ(first.corruptions(), second.corruptions());
  // Faults were injected, and a corrupted frame differs from the original in one bit.
  EXPECT_GT(first.drops(), 0);
  EXPECT_GT(first.corruptions(), 0);
  for (std::size_t i = 0; i < toController.size(); ++i) {
    if (!firstHost[i] || *firstHost[i] == toController[i]) continue;
    int bits = 0;
    for (std::size_t b = 0; b < toController[i].size(); ++b)
      bits += __builtin_popcount((*firstHost[i])[b] ^ toController[i][b]);
    EXPECT_EQ(bits, 1) << "frame " << i;
  }
  // Another seed, other faults.
  FaultInjector other(lossy(12));
  std::vector<Fate> otherHost;
  for (const Bytes& f : toController)
    otherHost.push_back(other.pass(FrameDirection::ToController, f));
  EXPECT_NE(otherHost, firstHost);
}

// Each sending of a frame is lost (dropped, or corrupted: rejected by the CRC) with the same
// probability, 0.2 + 0.8 · 0.2 = 0.36 here, whatever befell the one before: a first version drew
// a sending's drop from the same value as the previous sending's corruption (and its corruption
// from the other's drop), so a frame lost at its second sending was lost again at its third, and
// streams under faults waited out many more resend timeouts.
TEST(FaultInjector, EachSendingOfAFrameMeetsAnIndependentFate) {
  FaultInjector faults(lossy(3));
  long lost = 0, lostAgain = 0;
  for (std::uint16_t s = 0; s < 2000; ++s) {
    const Bytes frame = encodeFrame({MessageType::Ticks, s, encodePayload(Ticks{s, {{1, 2}}})});
    bool before = false;
    for (int sending = 0; sending < 5; ++sending) {
      const Fate fate = faults.pass(FrameDirection::ToController, frame);
      const bool now = !fate || *fate != frame;
      if (sending > 0) lost += before, lostAgain += before && now;
      before = now;
    }
  }
  EXPECT_NEAR(static_cast<double>(lost) / (2000 * 4), 0.36, 0.03);
  // Lost again after a loss: as often as at all (with the tie, about half the time).
  EXPECT_NEAR(static_cast<double>(lostAgain) / lost, 0.36, 0.04);
}

TEST(FaultInjector, AResentFrameMeetsAFateOfItsOwn) {
  const Bytes frame = hostFrames()[3];
  FaultInjector faults(lossy(5));
  long delivered = 0;
  for (int sending = 0; sending < 100; ++sending)
    if (faults.pass(FrameDirection::ToController, frame)) ++delivered;
  EXPECT_GT(delivered, 0);
  EXPECT_GT(faults.drops(), 0);
  // A new link counts the frames afresh: the same sendings meet the same fates again.
  FaultInjector again(lossy(5));
  std::vector<Fate> firstLink, secondLink;
  for (int sending = 0; sending < 10; ++sending)
    firstLink.push_back(again.pass(FrameDirection::ToController, frame));
  again.linkStarted(std::chrono::steady_clock::now());
  for (int sending = 0; sending < 10; ++sending)
    secondLink.push_back(again.pass(FrameDirection::ToController, frame));
  EXPECT_EQ(firstLink, secondLink);
}

}  // namespace
}  // namespace trajlab
