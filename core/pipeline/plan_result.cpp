#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"

#include <cmath>

#include "common/error.h"
#include "common/limits.h"
#include "eval/evaluate_piece.h"
#include "eval/servo_sampler.h"
#include "knots/desired_cursor.h"
#include "knots/knot_stream.h"
#include "metrics/metrics_meter.h"
#include "pipeline/knots_for_accuracy.h"
#include "plan/batch.h"
#include "plan/planner_settings.h"
#include "scenario/sim_checks.h"

namespace trajlab {

namespace {

Reference buildReference(const KnotSet& knots, const JointPath& jointPath, double dt,
                         const CancelToken* token) {
  Reference ref;
  ref.t = servoTimes(knots.time.front(), knots.time.back(), dt);
  ref.point.reserve(ref.t.size());
  ref.q.reserve(ref.t.size());
  DesiredCursor desired(jointPath);
  for (int k = 0; k <= knots.segments(); ++k) desired.addKnot(knots.time[k], knots.arcLength[k]);
  desired.finish();
  for (double t : ref.t) {
    if (token && ref.q.size() % kSamplesPerCancelCheck == 0) token->check();
    const DesiredState d = desired.at(t);
    ref.point.push_back(d.point);
    ref.q.push_back(d.q);
  }
  return ref;
}

}  // namespace

void checkStoredSegments(int segments) {
  if (segments > limits::kMaxStoredSegments)
    throw Error("knots.segments = " + std::to_string(segments) +
                ": the stored pipeline (the window, plan --out, simulate) keeps every knot and "
                "piece of every method, at most " +
                std::to_string(limits::kMaxStoredSegments) +
                " segments (compare, sweep, optimize and plan --stream plan on-line up to " +
                std::to_string(limits::kMaxSegments) + ")");
}

void checkStoredSamples(double duration, double servoPeriod) {
  const double samples = servoSampleBound(duration, servoPeriod);
  if (samples > limits::kMaxStoredSamples)
    throw Error("servo_period = " + fmt(servoPeriod) + " s over a " + fmt(duration) +
                " s path gives " + countText(samples) + " samples per method, more than the " +
                countText(limits::kMaxStoredSamples) +
                " TrajLab stores (raise the servo period, or stream: trajlab-cli plan --stream)");
}

std::vector<std::string> planningProblems(const Scenario& given) {
  // The checks of prepare() in its order, then the scenario's method planned as planMethod()
  // plans it (the knot count, blends and accelerations the planner refuses); a deviation spec
  // first becomes the Segments spec it asks for.
  try {
    const Scenario scenario = resolveKnots(given).scenario;
    checkServoPeriod(scenario.servoPeriod);
    KnotStream knots(scenario.path.build(), scenario.knots, scenario.timing,
                     Scara(scenario.robot.params()));
    checkStoredSegments(knots.segments());
    std::vector<JointKnot<double>> jointKnots;
    while (!knots.done()) {
      const Knot knot = knots.next();
      jointKnots.push_back({knot.time, {knot.q[0], knot.q[1]}});
    }
    const double duration = jointKnots.back().t;
    checkStoredSamples(duration, scenario.servoPeriod);
    checkSimulationSteps(duration, scenario);
    const Trajectory planned(planBatch(scenario.planner, jointKnots));
  } catch (const Error& e) {
    return {e.what()};
  }
  return {};
}

std::vector<JointKnot<double>> jointKnotsOf(const KnotSet& knots) {
  std::vector<JointKnot<double>> jointKnots;
  jointKnots.reserve(knots.time.size());
  for (int k = 0; k <= knots.segments(); ++k)
    jointKnots.push_back({knots.time[k], {knots.q[k][0], knots.q[k][1]}});
  return jointKnots;
}

PreparedScenario prepare(const Scenario& scenario, const CancelToken* token) {
  // A deviation spec: the search plans candidate n, then everything runs on the n it found.
  if (scenario.knots.mode == KnotSpec::Mode::Deviation) {
    ResolvedKnots resolved = resolveKnots(scenario, token);
    PreparedScenario prepared = prepare(resolved.scenario, token);
    prepared.knotSearch = std::move(resolved.search);
    return prepared;
  }
  checkServoPeriod(scenario.servoPeriod);
  Scara robot(scenario.robot.params());
  Path path = scenario.path.build();
  JointPath jointPath(path, robot);
  if (token) token->check();
  checkStoredSegments(KnotPlacement(path, scenario.knots).segments());
  KnotSet knots = buildKnots(jointPath, scenario.knots, scenario.timing);
  if (token) token->check();
  checkStoredSamples(knots.duration(), scenario.servoPeriod);
  checkSimulationSteps(knots.duration(), scenario);

  std::vector<JointKnot<double>> jointKnots = jointKnotsOf(knots);
  Reference reference = buildReference(knots, jointPath, scenario.servoPeriod, token);
  return {scenario,
          std::nullopt,
          std::move(robot),
          std::move(path),
          std::move(jointPath),
          std::move(knots),
          std::move(jointKnots),
          std::move(reference)};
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

PlanResult planMethod(const PreparedScenario& prepared, std::optional<Method> method,
                      const CancelToken* token) {
  PlannerSettings settings = prepared.scenario.planner;
  if (method) settings.method = *method;

  // Plan (the planner checks the settings against the knot count).
  Trajectory trajectory(planBatch(settings, prepared.jointKnots));
  if (token) token->check();

  // The pieces through the servo sampler on the reference's grid, sample for sample, each
  // measured as it is made; the knots and pieces measured too.
  const Reference& ref = prepared.reference;
  MetricsMeter meter(prepared.jointPath, true, prepared.scenario.robot.rateLimits());
  for (double t : prepared.knots.time) meter.addKnotTime(t);
  std::vector<Sample> samples;
  samples.reserve(ref.t.size());
  const auto emit = [&](double t, const Piece<double>& piece) {
    const size_t k = samples.size();
    if (token && k % kSamplesPerCancelCheck == 0) token->check();
    samples.push_back(sampleOf(piece, t, prepared.robot));
    samples.back().desired = ref.point[k];
    meter.addSample(samples.back(), ref.q[k]);
  };
  ServoSampler sampler(prepared.knots.time.front(), prepared.scenario.servoPeriod);
  for (const Piece<double>& piece : trajectory.pieces()) {
    meter.addPiece(piece);
    sampler.add(piece, emit);
  }
  sampler.finish(prepared.knots.time.back(), emit);
  Metrics metrics = meter.finish();
  return {settings, std::move(trajectory), std::move(samples), std::move(metrics)};
}

}  // namespace trajlab
