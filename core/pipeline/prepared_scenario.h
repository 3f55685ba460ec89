#pragma once
// The first step of the data flow: a scenario prepared once for every method (robot, path, joint
// path, knots, the reference every method is measured against), and the checks it makes.

#include <optional>
#include <string>
#include <vector>

#include "common/cancel_token.h"
#include "eval/sample.h"
#include "joint_path/joint_path.h"
#include "knots/knot_set.h"
#include "metrics/compute_metrics.h"
#include "path/path.h"
#include "pipeline/knot_search.h"
#include "plan/joint_knot.h"
#include "robot/scara.h"
#include "scenario/scenario.h"

namespace trajlab {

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

}  // namespace trajlab
