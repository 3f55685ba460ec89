#include "pipeline/stream_plan.h"

#include "eval/knot_sampler.h"
#include "knots/knot_stream.h"
#include "plan/planner_settings.h"

namespace trajlab {

namespace {

// The on-line scenario and the settings of the method streamed, checked against n.
struct StreamSetup {
  OnlineScenario online;
  PlannerSettings settings;
};

StreamSetup setUp(const Scenario& scenario, std::optional<Method> method,
                  const std::string& target) {
  StreamSetup setup{prepareOnline(scenario, "stream to " + target, "stream"), scenario.planner};
  if (method) setup.settings.method = *method;
  validate(setup.settings, setup.online.size.segments);
  return setup;
}

}  // namespace

StreamSize checkStream(const Scenario& scenario, std::optional<Method> method,
                       const std::string& target) {
  return setUp(scenario, method, target).online.size;
}

StreamSummary streamPlan(const Scenario& scenario, std::optional<Method> method,
                         const std::string& target,
                         const std::function<void(const Sample&)>& onSample) {
  const StreamSetup setup = setUp(scenario, method, target);
  const OnlineScenario& online = setup.online;
  KnotStream knots(online.jointPath, online.scenario.knots, online.scenario.timing);

  // Knot in, pieces out, samples out: nothing kept but the planner's window.
  KnotSampler sampler(setup.settings, knots.segments(), online.scenario.servoPeriod);
  StreamSummary summary{knots.segments(), 0, 0};
  const auto emit = [&](double t, const Piece<double>& piece) {
    onSample(sampleOf(piece, t, online.jointPath.robot()));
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
