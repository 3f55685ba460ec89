#pragma once
// Time-scale to fit: the uniform time scale k that makes a plan meet the tightest of its rate
// limits exactly. Every time times k (knots timed k times slower) gives the same joint path with
// its r-th derivative divided by k^r (velocity by k, acceleration by k², jerk by k³), exactly for
// the planners' polynomial pieces, so k = max over the limit checks of (largest / limit)^(1/r).

#include <string>

#include "knots/knot_spec.h"
#include "metrics/metrics.h"

namespace trajlab {

struct LimitFit {
  // False where no time scale fits: a limited derivative has an impulse (a velocity or an
  // acceleration jump, which scaling leaves a jump), or every limited value is zero (any scale
  // keeps the limits). `why` then says which.
  bool possible = false;
  double scale = 1;            // k: above 1 slows the plan down to fit, below 1 speeds it up
  double cycleTimeChange = 0;  // T·k − T [s]: what fitting costs (below 0: what it saves)
  int tightest = -1;           // the index in Metrics::limitChecks met exactly (or the impulse)
  std::string why;             // where not possible: "θ2's acceleration has an impulse …"
};

// The fit of `m`'s limit checks (none: not possible, "the scenario sets no robot.limits").
LimitFit fitLimits(const Metrics& m);

// The timing that times the motion k times slower: speed / k (Speed mode), duration · k
// (Duration), segment time · k (Equal), every taught time · k (Taught); the other modes' keys as
// they are.
TimingSpec timeScaledTiming(const TimingSpec& timing, double k);

}  // namespace trajlab
