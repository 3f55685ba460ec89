#include "pipeline/stream_plan.h"

#include <cmath>

#include "common/error.h"
#include "common/limits.h"
#include "eval/knot_sampler.h"
#include "knots/knot_stream.h"
#include "pipeline/knots_for_accuracy.h"

namespace trajlab {

namespace {

// What checkStream finds and streamPlan uses.
struct StreamSetup {
  Scenario scenario;    // as streamed: a deviation spec resolved into its Segments spec
  JointPath jointPath;  // the path with its robot, checked against reach and limits everywhere
  PlannerSettings settings;
  StreamSize size;
};

StreamSetup setUp(const Scenario& given, std::optional<Method> method, const std::string& target) {
  // The checks prepare() makes, in its order, on the knots a deviation spec asks for.
  Scenario scenario = resolveKnots(given).scenario;
  checkServoPeriod(scenario.servoPeriod);
  const Scara robot(scenario.robot.params());
  JointPath jointPath(scenario.path.build(), robot);
  StreamSetup setup{std::move(scenario), std::move(jointPath), given.planner, {}};
  if (method) setup.settings.method = *method;
  const Scenario& s = setup.scenario;
  const Path& path = setup.jointPath.path();
  const KnotPlacement placement(path, s.knots);
  checkTiming(s.timing);

  // t_n as KnotStream makes it, t_k = t_{k−1} + T_{k−1}, without the IK.
  const int n = placement.segments();
  double tn = 0;
  for (int k = 1; k <= n; ++k) tn += placement.duration(k, s.timing);
  const double samples = servoSampleBound(tn, s.servoPeriod);
  if (!(samples <= limits::kMaxStreamedSamples))
    throw Error("cannot stream to " + target + ": servo_period = " + fmt(s.servoPeriod) +
                " s over a " + fmt(tn) + " s motion gives " + countText(samples) +
                " samples, more than the limit of " + countText(limits::kMaxStreamedSamples) +
                " samples per stream (raise the servo period, or shorten the motion)");
  setup.size = {n, tn, static_cast<long>(samples)};
  validate(setup.settings, n);
  return setup;
}

}  // namespace

StreamSize checkStream(const Scenario& scenario, std::optional<Method> method,
                       const std::string& target) {
  return setUp(scenario, method, target).size;
}

StreamSummary streamPlan(const Scenario& scenario, std::optional<Method> method,
                         const std::string& target,
                         const std::function<void(const Sample&)>& onSample) {
  const StreamSetup setup = setUp(scenario, method, target);
  KnotStream knots(setup.jointPath, setup.scenario.knots, setup.scenario.timing);

  // Knot in, pieces out, samples out: nothing kept but the planner's window.
  KnotSampler sampler(setup.settings, knots.segments(), setup.scenario.servoPeriod);
  StreamSummary summary{knots.segments(), 0, 0};
  const auto emit = [&](double t, const Piece<double>& piece) {
    onSample(sampleOf(piece, t, setup.jointPath.robot()));
    ++summary.samples;
  };
  while (!knots.done()) {
    const Knot k = knots.next();
    sampler.push({k.time, {k.q[0], k.q[1]}}, emit);
  }
  sampler.finish(emit);
  summary.pieces = sampler.pieces();
  return summary;
}

}  // namespace trajlab
