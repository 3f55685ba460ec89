#pragma once
// Joint positions → pulses per timer period, per axis, with the remainder carried: the quantizer
// keeps the commanded count round(q·ppr) of the last period and sends the difference, so that the
// pulses of a whole trajectory sum to exactly round(q_end·ppr) − round(q_start·ppr) and the error
// never exceeds half a pulse, however long the run (round: half away from zero).

#include <array>
#include <cstdint>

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

}  // namespace trajlab
