#pragma once
// A robot's joint rate limits: how fast each joint may move (velocity), speed up (acceleration)
// and change its acceleration (jerk), the first, second and third derivative of q. Each kind is
// optional and holds one limit per joint [j1, j2].

#include <array>
#include <optional>

namespace trajlab {

enum class RateKind { Velocity, Acceleration, Jerk };
constexpr int kRateKinds = 3;
constexpr RateKind kRateKindList[kRateKinds] = {RateKind::Velocity, RateKind::Acceleration,
                                                RateKind::Jerk};

// The derivative of q a kind bounds: 1, 2, 3.
constexpr int derivativeOrder(RateKind kind) {
  return static_cast<int>(kind) + 1;
}
// "velocity", "acceleration", "jerk".
const char* rateKindName(RateKind kind);
// Its key in a scenario's robot.limits: "velocity_deg_s", "acceleration_deg_s2", "jerk_deg_s3".
const char* rateLimitKey(RateKind kind);
// The unit in degrees, as files write it: "deg/s", "deg/s^2", "deg/s^3".
const char* rateUnitDeg(RateKind kind);

// One optional [j1, j2] per kind, at the kind's index; the unit is the holder's to state
// (RobotSpec: deg/s, deg/s², deg/s³; the metrics: rad/s, rad/s², rad/s³).
using RateLimits = std::array<std::optional<std::array<double, 2>>, kRateKinds>;

// Whether any kind has a limit.
bool anyRateLimit(const RateLimits& limits);
// The same limits with every value times `factor` (degToRad(1) turns deg/s^k into rad/s^k).
RateLimits scaledRateLimits(const RateLimits& limits, double factor);

}  // namespace trajlab
