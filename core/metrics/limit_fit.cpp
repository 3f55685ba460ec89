#include "metrics/limit_fit.h"

#include <cmath>

namespace trajlab {

LimitFit fitLimits(const Metrics& m) {
  LimitFit fit;
  if (m.limitChecks.empty()) {
    fit.why = "the scenario sets no robot.limits";
    return fit;
  }
  // The largest scale any check asks for; an impulse asks for one no scale gives.
  double k = 0;
  for (std::size_t i = 0; i < m.limitChecks.size(); ++i) {
    const LimitCheck& check = m.limitChecks[i];
    const std::string what =
        "θ" + std::to_string(check.joint + 1) + "'s " + rateKindName(check.kind);
    if (check.impulse) {
      fit.tightest = static_cast<int>(i);
      fit.why = what + " has an impulse (a " +
                (check.kind == RateKind::Jerk ? "velocity or acceleration" : "velocity") +
                " jump), which no time scale removes";
      return fit;
    }
    const double needed = std::pow(check.largest / check.limit, 1.0 / derivativeOrder(check.kind));
    if (needed > k) {
      k = needed;
      fit.tightest = static_cast<int>(i);
    }
  }
  if (!(k > 0)) {
    fit.why = "every limited value is zero: any time scale keeps the limits";
    fit.tightest = -1;
    return fit;
  }
  fit.possible = true;
  fit.scale = k;
  fit.cycleTimeChange = m.duration * k - m.duration;
  return fit;
}

TimingSpec timeScaledTiming(const TimingSpec& timing, double k) {
  // Only the key the mode uses changes.
  TimingSpec scaled = timing;
  switch (timing.mode) {
    case TimingSpec::Mode::Speed:
      scaled.speed = timing.speed / k;
      break;
    case TimingSpec::Mode::Duration:
      scaled.duration = timing.duration * k;
      break;
    case TimingSpec::Mode::Equal:
      scaled.segmentTime = timing.segmentTime * k;
      break;
    case TimingSpec::Mode::Taught:
      for (double& t : scaled.times) t *= k;
      break;
  }
  return scaled;
}

}  // namespace trajlab
