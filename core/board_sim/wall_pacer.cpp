#include "board_sim/wall_pacer.h"

#include <thread>

namespace trajlab {

WallPacer::WallPacer(std::uint64_t cyclesPerSecond, double toleranceS, OnBehind onBehind)
    : cyclesPerSecond_(cyclesPerSecond),
      toleranceS_(toleranceS),
      onBehind_(std::move(onBehind)),
      origin_(Clock::now()) {}

void WallPacer::start(std::uint64_t cycle) {
  origin_ = Clock::now();
  originCycle_ = cycle;
}

void WallPacer::pace(std::uint64_t cycle) {
  const double simulatedS = static_cast<double>(cycle - originCycle_) / cyclesPerSecond_;
  const auto due = origin_ + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(simulatedS));
  const Clock::time_point now = Clock::now();
  if (due > now) {
    std::this_thread::sleep_until(due);
    return;
  }
  const double lagS = std::chrono::duration<double>(now - due).count();
  if (lagS <= toleranceS_) return;
  // Behind: the lag is lost, the clock starts again from here.
  if (fellBehindCount_ == 0 && onBehind_)
    onBehind_(lagS, static_cast<double>(cycle) / cyclesPerSecond_);
  ++fellBehindCount_;
  fellBehindS_ += lagS;
  origin_ = now;
  originCycle_ = cycle;
}

}  // namespace trajlab
