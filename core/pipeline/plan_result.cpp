#include "pipeline/plan_result.h"

#include <cmath>

#include "common/error.h"
#include "metrics/compute_metrics.h"
#include "plan/batch.h"

namespace trajlab {

namespace {

// Points checked along the path between knots, so that a chord through the base is refused.
constexpr int kReachChecks = 512;

Reference buildReference(const KnotSet& knots, const Path& path, const Scara& robot, double dt) {
  Reference ref;
  ref.t = servoTimes(knots.time.front(), knots.time.back(), dt);
  ref.point.reserve(ref.t.size());
  ref.q.reserve(ref.t.size());
  double near = knots.q.front()[0];
  for (double t : ref.t) {
    ref.point.push_back(path.pointAt(knots.desiredArcLength(t)));
    ref.q.push_back(robot.inverse(ref.point.back(), near));
    near = ref.q.back()[0];
  }
  return ref;
}

}  // namespace

void checkServoPeriod(double servoPeriod) {
  if (!(servoPeriod > 0) || !std::isfinite(servoPeriod))
    throw Error("servo_period = " + fmt(servoPeriod) + " must be positive [s]");
}

void checkPathReachable(const Path& path, const Scara& robot) {
  for (int k = 0; k <= kReachChecks; ++k) {
    const double s = path.length() * k / kReachChecks;
    const std::string reason = robot.unreachableReason(path.pointAt(s));
    if (!reason.empty())
      throw Error("path at s = " + fmt(s) + " m of " + fmt(path.length()) + " m: " + reason);
  }
}

std::vector<JointKnot<double>> jointKnotsOf(const KnotSet& knots) {
  std::vector<JointKnot<double>> jointKnots;
  jointKnots.reserve(knots.time.size());
  for (int k = 0; k <= knots.segments(); ++k)
    jointKnots.push_back({knots.time[k], {knots.q[k][0], knots.q[k][1]}});
  return jointKnots;
}

PreparedScenario prepare(const Scenario& scenario) {
  checkServoPeriod(scenario.servoPeriod);
  Scara robot(scenario.robot.params());
  Path path = scenario.path.build();
  checkPathReachable(path, robot);
  KnotSet knots = buildKnots(path, scenario.knots, scenario.timing, robot);

  std::vector<JointKnot<double>> jointKnots = jointKnotsOf(knots);
  Reference reference = buildReference(knots, path, robot, scenario.servoPeriod);
  return {scenario, std::move(robot), std::move(path), std::move(knots), std::move(jointKnots),
          std::move(reference)};
}

std::vector<Sample> sampleTrajectory(const PreparedScenario& prepared, const Trajectory& trajectory) {
  const Reference& ref = prepared.reference;
  const std::vector<JointState> states = trajectory.statesAt(ref.t);
  std::vector<Sample> samples(ref.t.size());
  for (size_t k = 0; k < ref.t.size(); ++k) {
    Sample& s = samples[k];
    const JointState& state = states[k];
    s.t = ref.t[k];
    s.q = state.q;
    s.dq = state.dq;
    s.ddq = state.ddq;
    s.tool = prepared.robot.forward(state.q);
    s.desired = ref.point[k];
  }
  return samples;
}

PlanResult planMethod(const PreparedScenario& prepared, std::optional<Method> method) {
  PlannerSettings settings = prepared.scenario.planner;
  if (method) settings.method = *method;
  validate(settings, prepared.knots.segments());

  // Plan, sample, measure: one way, each step a value.
  Trajectory trajectory(planBatch(settings, prepared.jointKnots));
  std::vector<Sample> samples = sampleTrajectory(prepared, trajectory);
  Metrics metrics = computeMetrics(prepared, trajectory, samples);
  return {settings, std::move(trajectory), std::move(samples), std::move(metrics)};
}

}  // namespace trajlab
