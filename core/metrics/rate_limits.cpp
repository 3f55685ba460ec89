#include "metrics/rate_limits.h"

namespace trajlab {

const char* rateKindName(RateKind kind) {
  switch (kind) {
    case RateKind::Velocity:
      return "velocity";
    case RateKind::Acceleration:
      return "acceleration";
    case RateKind::Jerk:
      break;
  }
  return "jerk";
}

const char* rateLimitKey(RateKind kind) {
  static const char* keys[kRateKinds] = {"velocity_deg_s", "acceleration_deg_s2", "jerk_deg_s3"};
  return keys[static_cast<int>(kind)];
}

const char* rateUnitDeg(RateKind kind) {
  switch (kind) {
    case RateKind::Velocity:
      return "deg/s";
    case RateKind::Acceleration:
      return "deg/s^2";
    case RateKind::Jerk:
      break;
  }
  return "deg/s^3";
}

bool anyRateLimit(const RateLimits& limits) {
  for (const auto& limit : limits)
    if (limit) return true;
  return false;
}

RateLimits scaledRateLimits(const RateLimits& limits, double factor) {
  RateLimits out = limits;
  for (auto& limit : out)
    if (limit)
      for (double& value : *limit) value *= factor;
  return out;
}

}  // namespace trajlab
