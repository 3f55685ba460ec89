#include "metrics/limit_meter.h"

#include <algorithm>
#include <cmath>

#include "metrics/metrics_meter.h"
#include "metrics/piece_derivative.h"
#include "metrics/poly_extremes.h"

namespace trajlab {

LimitMeter::LimitMeter(const RateLimits& limits) {
  for (RateKind kind : kRateKindList) {
    const auto& limit = limits[static_cast<int>(kind)];
    if (!limit) continue;
    for (int j = 0; j < kJoints; ++j) checks_.push_back({j, kind, (*limit)[j], 0, false, {}});
  }
}

void LimitMeter::exceedAt(LimitCheck& check, double t) {
  if (!check.firstExceeded || t < *check.firstExceeded) check.firstExceeded = t;
}

void LimitMeter::addPiece(const Piece<double>& piece) {
  for (LimitCheck& check : checks_) {
    const PieceDerivative d = pieceDerivative(piece, check.joint, derivativeOrder(check.kind));
    const double largest = maxAbsOnInterval(d.c.data(), d.degree, piece.duration);
    check.largest = std::max(check.largest, largest);
    // The first crossing is searched only in a piece that crosses, and only before the first
    // one found.
    const double bound = check.limit * (1 + kLimitTolerance);
    if (largest <= bound || (check.firstExceeded && *check.firstExceeded <= piece.t0)) continue;
    if (const auto tau = firstAbove(d.c.data(), d.degree, piece.duration, bound))
      exceedAt(check, piece.t0 + *tau);
  }
}

void LimitMeter::addBreak(double t, const JointState& before, const JointState& after) {
  for (LimitCheck& check : checks_) {
    const int j = check.joint;
    const bool velocityJump = std::abs(after.dq[j] - before.dq[j]) > kVelocityJumpTolerance;
    const bool accelerationJump =
        std::abs(after.ddq[j] - before.ddq[j]) > kAccelerationJumpTolerance;
    const bool impulse = (check.kind == RateKind::Acceleration && velocityJump) ||
                         (check.kind == RateKind::Jerk && (velocityJump || accelerationJump));
    if (!impulse) continue;
    check.impulse = true;
    exceedAt(check, t);
  }
}

}  // namespace trajlab
