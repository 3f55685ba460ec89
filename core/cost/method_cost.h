#pragma once
// The computation cost of a method, counted by running TrajLab's own planner and evaluator on the
// Counted number type: planning (pushing the knots through the on-line planner) and evaluation
// (h evaluations per segment of the joint positions, as a servo loop needs them).

#include <functional>
#include <vector>

#include "cost/cost_formula.h"
#include "plan/joint_knot.h"
#include "plan/method_id.h"
#include "plan/planner_settings.h"

namespace trajlab {

// Joint knots P_0 … P_n for a path of n segments.
using KnotSource = std::function<std::vector<JointKnot<double>>(int segments)>;

struct MethodCost {
  Method method{};
  int segments = 0;     // n of the measured run
  int evaluations = 0;  // h per segment of the measured run
  OpCounts planning;    // planning all n segments, both joints
  OpCounts evaluation;  // h evaluations in each of the n segments, both joints
  // Both joints, in the paper's form, fitted on n = kFitSegments[0…1] and checked on the others.
  CostFormula formula;
  bool linearInN = true;  // the fit reproduces the counts at every other n of kFitSegments
};

// The n the formulas are fitted and checked on: n ≡ 2 (mod 6) like the paper's n = 8, so that the
// block structure (pairs, triples) is the same at every n.
constexpr int kFitSegments[] = {8, 14, 20, 26};

// Evaluation cost per segment is that of the segment's dearest piece (the worst case a servo tick
// must afford; an LSPB segment has three pieces). Counts are for both joints of the SCARA: the
// planner shares the time arithmetic (T, 1/T, τ) between them, so a per-joint count would not be
// an integer. The paper's Table 1 counts one joint; compare with twice its values.
MethodCost measureCost(const PlannerSettings& settings, int segments, int evaluations,
                       const KnotSource& knots);

// Both-joint counts of planning all of `knots`, and of one evaluation of each segment's dearest
// piece.
OpCounts countPlanning(const PlannerSettings& settings,
                       const std::vector<JointKnot<double>>& knots);
OpCounts countEvaluationPerStep(const PlannerSettings& settings,
                                const std::vector<JointKnot<double>>& knots);

}  // namespace trajlab
