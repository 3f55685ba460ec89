#include "emulator/fault_injector.h"

#include "link/frame.h"

namespace trajlab {

namespace {

// splitmix64's finaliser: a well-mixed 64-bit value of `z`, the same on every platform.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// FNV-1a of `bytes`.
std::uint64_t hashOf(const std::vector<std::uint8_t>& bytes) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (std::uint8_t b : bytes) h = (h ^ b) * 0x100000001B3ull;
  return h;
}

// A draw in [0, 1) from `key`, one per `salt` (the drop, the corruption, the bit).
double uniform(std::uint64_t key, std::uint64_t salt) {
  return static_cast<double>(mix(key ^ salt) >> 11) * 0x1.0p-53;
}

}  // namespace

FaultInjector::FaultInjector(const FaultSettings& settings) : settings_(settings) {}

std::optional<std::vector<std::uint8_t>> FaultInjector::pass(FrameDirection direction,
                                                             std::vector<std::uint8_t> frame) {
  if (settings_.drop <= 0 && settings_.corrupt <= 0) return frame;
  // The frame's key: the seed, the direction, its bytes and the times they passed before, each
  // mixed in before the next (a key linear in two of them would tie one sending's draws to
  // another's: a resend corrupted, say, to the next one's drop).
  Seen& seen = seen_[static_cast<int>(direction)];
  if (seen.size() >= kRemembered) seen.clear();
  const std::uint64_t bytes = hashOf(frame);
  const std::uint32_t before = seen[bytes]++;
  const std::uint64_t key =
      mix(mix(mix(mix(settings_.seed) ^ static_cast<std::uint64_t>(direction)) ^ bytes) ^ before);
  if (settings_.drop > 0 && uniform(key, 1) < settings_.drop) {
    ++dropped_;
    return std::nullopt;
  }
  if (settings_.corrupt > 0 && uniform(key, 2) < settings_.corrupt) {
    ++corrupted_;
    // A bit after the header: in the payload or the CRC.
    const std::size_t span = frame.size() - kFrameHeaderSize;
    const auto bit = static_cast<std::size_t>(uniform(key, 3) * static_cast<double>(span * 8));
    frame[kFrameHeaderSize + bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
  }
  return frame;
}

bool FaultInjector::disconnectDue(std::chrono::steady_clock::time_point now) {
  if (!settings_.disconnectEveryMs ||
      now - periodStart_ < std::chrono::milliseconds(*settings_.disconnectEveryMs))
    return false;
  periodStart_ = now;
  return true;
}

void FaultInjector::linkStarted(std::chrono::steady_clock::time_point now) {
  for (Seen& seen : seen_) seen.clear();
  if (settings_.disconnectEveryMs &&
      now - periodStart_ >= std::chrono::milliseconds(*settings_.disconnectEveryMs))
    periodStart_ = now;
}

}  // namespace trajlab
