#pragma once
// The one-way data flow of TrajLab as plain values:
// scenario → knots → planner pieces → samples → metrics. The GUI, the CLI and the tests all call
// these functions; nothing else plans.

#include <optional>
#include <string>
#include <vector>

#include "common/cancel_token.h"
#include "eval/sample.h"
#include "eval/trajectory.h"
#include "joint_path/joint_path.h"
#include "knots/knot_set.h"
#include "metrics/compute_metrics.h"
#include "path/path.h"
#include "pipeline/knot_search.h"
#include "plan/method.h"
#include "robot/scara.h"
#include "scenario/scenario.h"

namespace trajlab {

// Servo samples between two looks at a cancel token, in the stored and the on-line pipeline.
constexpr long kSamplesPerCancelCheck = 1 << 14;

// What is computed once per scenario and shared by every method.
struct PreparedScenario {
  Scenario scenario;  // as planned: a deviation spec resolved into its Segments spec
  std::optional<KnotSearch> knotSearch;  // what resolved it (knots.mode = "deviation" only)
  Scara robot;
  Path path;
  JointPath jointPath;  // the path in joint space, checked against reach and limits everywhere
  KnotSet knots;
  std::vector<JointKnot<double>> jointKnots;  // the planner's input
  Reference reference;

  // What every method's trajectory is measured against (the metrics' view of this).
  DesiredMotion desired() const { return {path, jointPath, knots, reference}; }
};

// The planner's input from a knot set: knot times and joint values.
std::vector<JointKnot<double>> jointKnotsOf(const KnotSet& knots);

// The checks prepare() makes, in this order: a positive, finite servo period [s]; a path the robot
// follows within reach and joint limits everywhere (JointPath); the knots, at most
// limits::kMaxStoredSegments of them; then no more samples than it stores and no more MuJoCo steps
// than a simulation takes (scenario/sim_checks.h: checkSimulationSteps). Each throws Error naming
// the value and the rule.
// The stored pipeline keeps every knot and piece: Error "knots.segments = 1000000: the stored
// pipeline … at most 100000 segments (…)" beyond limits::kMaxStoredSegments.
void checkStoredSegments(int segments);
// The stored pipeline keeps every sample of every method: at most limits::kMaxStoredSamples per
// method; streaming has no such limit. Throws Error naming the servo period and the count.
void checkStoredSamples(double duration, double servoPeriod);

// Every problem prepare() and planMethod() (the scenario's own method) would refuse the scenario
// for: prepare()'s checks, then the scenario's method planned (not sampled) on its knots, as
// planMethod() plans it; a deviation spec is resolved first (resolveKnots: a tolerance no n meets
// is the problem). What `validate` reports beyond the file's own checks. Empty: it plans, and
// simulate and the window take it.
std::vector<std::string> planningProblems(const Scenario& scenario);

// Builds robot, path and knots; throws Error (the first problem) when the scenario is bad. A
// deviation spec is resolved first (resolveKnots, once), and everything after runs on the
// Segments spec it found.
// With a token, it is checked between the steps and while the reference is built (throws
// Cancelled once cancelled).
PreparedScenario prepare(const Scenario& scenario, const CancelToken* token = nullptr);

// Everything TrajLab knows about one method on one scenario.
struct PlanResult {
  PlannerSettings settings;     // scenario.planner with the method in use
  Trajectory trajectory;        // the planner's pieces (empty when measured on-line)
  std::vector<Sample> samples;  // at the servo period: t_k = t_0 + k·dt, plus t_n (ditto)
  Metrics metrics;
};

// Plans, samples and measures one method (default: the scenario's own): every sample measured as
// it is made (MetricsMeter, the per-knot lists kept). Throws Error when the method cannot run on
// these knots (too few, bad settings).
// With a token, it is checked after planning and while sampling.
PlanResult planMethod(const PreparedScenario& prepared, std::optional<Method> method = {},
                      const CancelToken* token = nullptr);

// One sample of a piece at time t [s], with FK (desired point left at zero).
Sample sampleOf(const Piece<double>& piece, double t, const Scara& robot);

}  // namespace trajlab
