#include "link/rate_limits_in_pulses.h"

namespace trajlab {

std::array<AxisLimitsInPulses, kAxes> rateLimitsInPulses(const RateLimits& limitsRad,
                                                         const Hello& hello) {
  std::array<AxisLimitsInPulses, kAxes> out{};
  const auto& velocity = limitsRad[static_cast<int>(RateKind::Velocity)];
  const auto& acceleration = limitsRad[static_cast<int>(RateKind::Acceleration)];
  for (std::size_t i = 0; i < kAxes; ++i) {
    const double perRad = hello.axes[i].pulsesPerRad;
    if (velocity) out[i].rate = (*velocity)[i] * perRad;
    if (acceleration) out[i].accel = (*acceleration)[i] * perRad;
  }
  return out;
}

}  // namespace trajlab
