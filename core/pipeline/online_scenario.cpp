#include "pipeline/online_scenario.h"

#include "common/error.h"
#include "common/limits.h"
#include "eval/servo_sampler.h"
#include "knots/knot_stream.h"
#include "pipeline/knots_for_accuracy.h"

namespace trajlab {

OnlineScenario prepareOnline(const Scenario& given, const std::string& action,
                             const std::string& unit) {
  // The checks prepare() makes, in its order, on the knots a deviation spec asks for.
  ResolvedKnots resolved = resolveKnots(given);
  checkServoPeriod(resolved.scenario.servoPeriod);
  const Scara robot(resolved.scenario.robot.params());
  JointPath jointPath(resolved.scenario.path.build(), robot);
  OnlineScenario online{
      std::move(resolved.scenario), std::move(resolved.search), std::move(jointPath), {}};
  const Scenario& s = online.scenario;
  const KnotPlacement placement(online.jointPath.path(), s.knots);
  checkTiming(s.timing);

  // t_n as KnotStream makes it, t_k = t_{k−1} + T_{k−1}, without the IK.
  const int n = placement.segments();
  double tn = 0;
  for (int k = 1; k <= n; ++k) tn += placement.duration(k, s.timing);
  const double samples = servoSampleBound(tn, s.servoPeriod);
  if (!(samples <= limits::kMaxStreamedSamples))
    throw Error("cannot " + action + ": servo_period = " + fmt(s.servoPeriod) + " s over a " +
                fmt(tn) + " s motion gives " + countText(samples) +
                " samples, more than the limit of " + countText(limits::kMaxStreamedSamples) +
                " samples per " + unit + " (raise the servo period, or shorten the motion)");
  online.size = {n, tn, static_cast<long>(samples)};
  return online;
}

}  // namespace trajlab
