#pragma once
// A scenario's joint rate limits (robot.limits) in a controller's units: what its HELLO announces
// per axis (max_pulse_rate [pulses/s], max_pulse_accel [pulses/s²]) is the same kind of limit, so
// the Stream workspace shows both side by side.

#include <array>
#include <optional>

#include "link/messages.h"
#include "metrics/rate_limits.h"

namespace trajlab {

// One axis: the scenario's velocity and acceleration limits at the axis' resolution; none where
// the scenario sets none (jerk has no HELLO counterpart).
struct AxisLimitsInPulses {
  std::optional<double> rate;   // velocity limit · pulses_per_rad [pulses/s]
  std::optional<double> accel;  // acceleration limit · pulses_per_rad [pulses/s²]
};

// `limitsRad` (SI: RobotSpec::rateLimits()) at each axis' pulses_per_rad of `hello`.
std::array<AxisLimitsInPulses, kAxes> rateLimitsInPulses(const RateLimits& limitsRad,
                                                         const Hello& hello);

}  // namespace trajlab
