#pragma once
// Joint positions → pulses per timer period, per axis, with the remainder carried: the quantizer
// keeps the commanded count round(q·ppr) of the last period and sends the difference, so that the
// pulses of a whole trajectory sum to exactly round(q_end·ppr) − round(q_start·ppr) and the error
// never exceeds half a pulse, however long the run (round: half away from zero).

#include <array>
#include <cstdint>
#include <optional>

#include "link/messages.h"

namespace trajlab {

class PulseQuantizer {
 public:
  // Starts at `qStart` [rad] per axis with `pulsesPerRad` [pulses/rad] (> 0, finite) per axis.
  // Error "pulse quantizer: pulses_per_rad[1] = 0, must be > 0 and finite".
  PulseQuantizer(std::array<double, kAxes> pulsesPerRad, std::array<double, kAxes> qStart);

  // The pulses [pulses] of the period that ends at `q` [rad], per axis. Error "pulse quantizer:
  // q[0] = inf rad is not finite" or "… = 1e+20 rad is beyond ±9e15 pulses".
  std::array<std::int64_t, kAxes> step(std::array<double, kAxes> q);

  // The commanded count round(q·ppr) of the last position [pulses], per axis.
  const std::array<std::int64_t, kAxes>& count() const { return count_; }

 private:
  std::int64_t quantize(double q, std::size_t axis) const;

  std::array<double, kAxes> pulsesPerRad_;
  std::array<std::int64_t, kAxes> count_{};
};

// Positions on the timer grid, in time order, into ticks: the first position is where the run
// starts (it ends no period), each later one ends a period. The one conversion: the host's tick
// stream and the emulated controller's trajectory CPU both make their ticks with it.
class GridTicker {
 public:
  // `pulsesPerRad` [pulses/rad] per axis, checked as PulseQuantizer does.
  explicit GridTicker(std::array<double, kAxes> pulsesPerRad);

  // The pulses of the period that ends at `q` [rad], or nothing for the first position.
  std::optional<std::array<std::int64_t, kAxes>> add(std::array<double, kAxes> q);

  // The commanded count of the first position [pulses], once there is one.
  const std::optional<std::array<std::int64_t, kAxes>>& startCount() const { return start_; }

 private:
  std::array<double, kAxes> pulsesPerRad_;
  std::optional<PulseQuantizer> quantizer_;
  std::optional<std::array<std::int64_t, kAxes>> start_;
};

}  // namespace trajlab
