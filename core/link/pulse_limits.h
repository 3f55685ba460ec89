#pragma once
// What an axis of the controller can follow, in pulses per timer period: the rule the host checks
// a stream against before its first frame and the emulated controller applies to every entry it
// executes (spec "Axis limits"). Quantisation is allowed for: a rate r within max_pulse_rate gives
// floor or ceil of r·dt pulses, so a period may hold ceil(max_pulse_rate·dt) pulses; a change of
// rate within max_pulse_accel changes the pulses of consecutive periods by at most
// max_pulse_accel·dt², plus one pulse from each period's rounding.

#include <cstdint>
#include <string>

namespace trajlab {

struct PulseLimits {
  std::int64_t maxPulses = 0;  // most pulses in one period [pulses]: ceil(max_pulse_rate·dt)
  std::int64_t maxChange =
      0;  // most change between periods [pulses]: ceil(max_pulse_accel·dt²) + 1
};

// The limits of an axis with `maxPulseRate` [pulses/s] and `maxPulseAccel` [pulses/s²] under a
// timer period of `periodUs` [µs].
PulseLimits pulseLimits(std::uint32_t maxPulseRate, std::uint32_t maxPulseAccel,
                        std::uint32_t periodUs);

// Whether a period of `pulses` after one of `previous` is within `limits` (the check every tick
// makes; pulseLimitReason says why not).
inline bool withinPulseLimits(std::int64_t previous, std::int64_t pulses,
                              const PulseLimits& limits) {
  const std::int64_t change = pulses - previous;
  return (pulses < 0 ? -pulses : pulses) <= limits.maxPulses &&
         (change < 0 ? -change : change) <= limits.maxChange;
}

// "" when a period of `pulses` after one of `previous` is within `limits`; otherwise why not, as
// "412 pulses in a period is beyond max_pulse_rate (at most 240 a period)" or "a change of 40
// pulses between periods (from 2 to 42) is beyond max_pulse_accel (at most 33)".
std::string pulseLimitReason(std::int64_t previous, std::int64_t pulses, const PulseLimits& limits);

}  // namespace trajlab
