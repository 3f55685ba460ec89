#include "pipeline/plan_result.h"

#include <cmath>

#include "common/error.h"
#include "eval/evaluate_piece.h"
#include "eval/servo_sampler.h"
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

void checkStoredSamples(double duration, double servoPeriod) {
  const double samples = std::floor(duration / servoPeriod) + 2;
  if (samples > kMaxStoredSamples)
    throw Error("servo_period = " + fmt(servoPeriod) + " s over a " + fmt(duration) +
                " s path gives " + fmt(samples) + " samples per method, more than the " +
                fmt(kMaxStoredSamples) +
                " TrajLab stores (raise the servo period, or stream: trajlab-cli plan --stream)");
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
  checkStoredSamples(knots.duration(), scenario.servoPeriod);

  std::vector<JointKnot<double>> jointKnots = jointKnotsOf(knots);
  Reference reference = buildReference(knots, path, robot, scenario.servoPeriod);
  return {scenario,         std::move(robot),      std::move(path),
          std::move(knots), std::move(jointKnots), std::move(reference)};
}

Sample sampleOf(const Piece<double>& piece, double t, const Scara& robot) {
  // Position, velocity and acceleration only, then the tool point.
  const PieceValue<double> v = evaluatePiece<double, 2>(piece, t - piece.t0);
  Sample s;
  s.t = t;
  s.q = {v.q[0], v.q[1]};
  s.dq = {v.dq[0], v.dq[1]};
  s.ddq = {v.ddq[0], v.ddq[1]};
  s.tool = robot.forward(s.q);
  return s;
}

std::vector<Sample> sampleTrajectory(const PreparedScenario& prepared,
                                     const Trajectory& trajectory) {
  // The pieces through the servo sampler: the grid of the reference, sample for sample.
  const Reference& ref = prepared.reference;
  std::vector<Sample> samples;
  samples.reserve(ref.t.size());
  const auto emit = [&](double t, const Piece<double>& piece) {
    samples.push_back(sampleOf(piece, t, prepared.robot));
    samples.back().desired = ref.point[samples.size() - 1];
  };
  ServoSampler sampler(prepared.knots.time.front(), prepared.scenario.servoPeriod);
  for (const Piece<double>& piece : trajectory.pieces()) sampler.add(piece, emit);
  sampler.finish(prepared.knots.time.back(), emit);
  return samples;
}

PlanResult planMethod(const PreparedScenario& prepared, std::optional<Method> method) {
  PlannerSettings settings = prepared.scenario.planner;
  if (method) settings.method = *method;

  // Plan (the planner checks the settings against the knot count), sample, measure.
  Trajectory trajectory(planBatch(settings, prepared.jointKnots));
  std::vector<Sample> samples = sampleTrajectory(prepared, trajectory);
  Metrics metrics = computeMetrics(prepared, trajectory, samples);
  return {settings, std::move(trajectory), std::move(samples), std::move(metrics)};
}

}  // namespace trajlab
