#pragma once
// Simulated time held to wall-clock time, as the real board's crystal is: the simulation sleeps
// when it is ahead, and when it falls behind by more than a tolerance it counts the lag, says so
// once (the callback), and carries on from there (it never runs fast to catch up: the board's
// clock would then run fast against the host's).

#include <chrono>
#include <cstdint>
#include <functional>

namespace trajlab {

class WallPacer {
 public:
  using Clock = std::chrono::steady_clock;
  // The first fall behind: the lag [s] and the simulated time it happened at [s].
  using OnBehind = std::function<void(double lagS, double atS)>;

  // `cyclesPerSecond` of simulated time; lags beyond `toleranceS` count.
  WallPacer(std::uint64_t cyclesPerSecond, double toleranceS, OnBehind onBehind = {});

  // The wall clock starts now, at simulated `cycle`.
  void start(std::uint64_t cycle);
  // The simulation has reached `cycle`: sleeps until the wall clock has too.
  void pace(std::uint64_t cycle);

  // Simulated time lost to falling behind [s], and how often it fell behind.
  double fellBehindS() const { return fellBehindS_; }
  std::uint64_t fellBehindCount() const { return fellBehindCount_; }

 private:
  std::uint64_t cyclesPerSecond_;
  double toleranceS_;
  OnBehind onBehind_;
  Clock::time_point origin_;  // wall time of cycle originCycle_
  std::uint64_t originCycle_ = 0;
  double fellBehindS_ = 0;
  std::uint64_t fellBehindCount_ = 0;
};

}  // namespace trajlab
