#include "emulator/fault_injector.h"

#include "link/frame.h"

namespace trajlab {

FaultInjector::FaultInjector(const FaultSettings& settings)
    : settings_(settings), state_(settings.seed) {}

double FaultInjector::uniform() {
  // splitmix64: the same sequence for a seed on every platform.
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

FaultInjector::Fate FaultInjector::fate() {
  if (settings_.drop > 0 && uniform() < settings_.drop) {
    ++dropped_;
    return Fate::Drop;
  }
  if (settings_.corrupt > 0 && uniform() < settings_.corrupt) {
    ++corrupted_;
    return Fate::Corrupt;
  }
  return Fate::Deliver;
}

bool FaultInjector::disconnectDue(std::chrono::steady_clock::time_point now) {
  if (!settings_.disconnectEveryMs ||
      now - periodStart_ < std::chrono::milliseconds(*settings_.disconnectEveryMs))
    return false;
  periodStart_ = now;
  return true;
}

void FaultInjector::linkStarted(std::chrono::steady_clock::time_point now) {
  if (settings_.disconnectEveryMs &&
      now - periodStart_ >= std::chrono::milliseconds(*settings_.disconnectEveryMs))
    periodStart_ = now;
}

std::vector<std::uint8_t> FaultInjector::corrupted(std::vector<std::uint8_t> frame) {
  // A bit after the header: in the payload or the CRC.
  const std::size_t span = frame.size() - kFrameHeaderSize;
  const auto bit = static_cast<std::size_t>(uniform() * static_cast<double>(span * 8));
  frame[kFrameHeaderSize + bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
  return frame;
}

}  // namespace trajlab
