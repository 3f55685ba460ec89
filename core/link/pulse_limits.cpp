#include "link/pulse_limits.h"

#include <cmath>
#include <cstdlib>

namespace trajlab {

PulseLimits pulseLimits(std::uint32_t maxPulseRate, std::uint32_t maxPulseAccel,
                        std::uint32_t periodUs) {
  const double dt = periodUs * 1e-6;
  return {static_cast<std::int64_t>(std::ceil(maxPulseRate * dt - 1e-9)),
          static_cast<std::int64_t>(std::ceil(maxPulseAccel * dt * dt - 1e-9)) + 1};
}

std::string pulseLimitReason(std::int64_t previous, std::int64_t pulses,
                             const PulseLimits& limits) {
  if (withinPulseLimits(previous, pulses, limits)) return "";
  // Which of the two it breaks, the rate first.
  if (std::llabs(pulses) > limits.maxPulses)
    return std::to_string(pulses) + " pulses in a period is beyond max_pulse_rate (at most " +
           std::to_string(limits.maxPulses) + " a period)";
  return "a change of " + std::to_string(pulses - previous) + " pulses between periods (from " +
         std::to_string(previous) + " to " + std::to_string(pulses) +
         ") is beyond max_pulse_accel (at most " + std::to_string(limits.maxChange) + ")";
}

}  // namespace trajlab
