#pragma once
// The rate-limit checks of a planned motion (robot.limits), measured as the pieces come: each
// piece and each break between pieces seen once, in time order, nothing kept that grows with the
// motion. Exact for the polynomial pieces: the largest |value| from the pieces' extremes, the first
// time above a limit from the roots of p ∓ limit.

#include <vector>

#include "eval/trajectory.h"
#include "metrics/metrics.h"

namespace trajlab {

class LimitMeter {
 public:
  // `limits` in SI (rad/s, rad/s², rad/s³); none: the meter checks nothing.
  explicit LimitMeter(const RateLimits& limits);

  // The next piece's finite values.
  void addPiece(const Piece<double>& piece);
  // A break at time t (a knot, or an end against rest): a velocity jump is an impulse of the
  // acceleration and the jerk, an acceleration jump one of the jerk (the jump tolerances of
  // metrics/metrics_meter.h).
  void addBreak(double t, const JointState& before, const JointState& after);

  // The checks, in Metrics::limitChecks' order.
  const std::vector<LimitCheck>& checks() const { return checks_; }

 private:
  void exceedAt(LimitCheck& check, double t);
  std::vector<LimitCheck> checks_;
};

}  // namespace trajlab
