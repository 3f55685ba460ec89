#include "cost/method_cost.h"

#include <cmath>
#include <map>

#include "cost/counted.h"
#include "eval/evaluate_piece.h"
#include "plan/batch.h"
#include "plan/planner_settings.h"

namespace trajlab {

extern template class OnlinePlanner<Counted>;
extern template std::vector<Piece<Counted>> planBatch(const PlannerSettings&,
                                                      const std::vector<JointKnot<Counted>>&);

namespace {

std::vector<JointKnot<Counted>> counted(const std::vector<JointKnot<double>>& knots) {
  std::vector<JointKnot<Counted>> out;
  out.reserve(knots.size());
  for (const auto& k : knots) out.push_back({k.t, {k.q[0], k.q[1]}});
  return out;
}

// Fits c(n) = A·n + C through the first two n and checks the others.
LinearCount fit(const std::int64_t (&values)[4], bool& exact) {
  const double span = kFitSegments[1] - kFitSegments[0];
  LinearCount c;
  c.perSegment = static_cast<double>(values[1] - values[0]) / span;
  c.constant = static_cast<double>(values[0]) - c.perSegment * kFitSegments[0];
  for (int i = 0; i < 4; ++i)
    exact = exact && std::abs(c.perSegment * kFitSegments[i] + c.constant -
                              static_cast<double>(values[i])) < 1e-9;
  return c;
}

}  // namespace

OpCounts countPlanning(const PlannerSettings& settings,
                       const std::vector<JointKnot<double>>& knots) {
  const std::vector<JointKnot<Counted>> input = counted(knots);
  return countOperations([&] { planBatch(settings, input); });
}

OpCounts countEvaluationPerStep(const PlannerSettings& settings,
                                const std::vector<JointKnot<double>>& knots) {
  const std::vector<Piece<Counted>> pieces = planBatch(settings, counted(knots));
  // One evaluation of each piece (local time from the servo clock, then the positions), keeping
  // the dearest piece of every segment.
  std::map<int, OpCounts> dearest;
  for (const Piece<Counted>& piece : pieces) {
    const Counted t = piece.t0 + 0.5 * static_cast<double>(piece.duration);  // a servo time
    const OpCounts c = countOperations([&] { evaluatePiece<Counted, 0>(piece, t - piece.t0); });
    OpCounts& worst = dearest[piece.segment];
    if (mc68000Clocks(c) > mc68000Clocks(worst)) worst = c;
  }
  OpCounts total;
  for (const auto& [segment, c] : dearest) total += c;
  return total;
}

MethodCost measureCost(const PlannerSettings& settings, int segments, int evaluations,
                       const KnotSource& knots) {
  MethodCost cost;
  cost.method = settings.method;
  cost.segments = segments;
  cost.evaluations = evaluations;

  // The requested run: counted directly.
  const std::vector<JointKnot<double>> path = knots(segments);
  cost.planning = countPlanning(settings, path);
  const OpCounts perStep = countEvaluationPerStep(settings, path);
  cost.evaluation = perStep * evaluations;

  // The formula: planning and per-evaluation counts at the fit n, each linear in n.
  OpCounts plan[4], step[4];
  for (int i = 0; i < 4; ++i) {
    const std::vector<JointKnot<double>> fitPath = knots(kFitSegments[i]);
    plan[i] = countPlanning(settings, fitPath);
    step[i] = countEvaluationPerStep(settings, fitPath);
  }
  const auto fitOp = [&](std::int64_t OpCounts::*op) {
    const std::int64_t p[4] = {plan[0].*op, plan[1].*op, plan[2].*op, plan[3].*op};
    const std::int64_t e[4] = {step[0].*op, step[1].*op, step[2].*op, step[3].*op};
    LinearCount c = fit(p, cost.linearInN);
    const LinearCount ev = fit(e, cost.linearInN);
    c.perSegmentPerEval = ev.perSegment;
    c.constantPerEval = ev.constant;
    return c;
  };
  cost.formula.add = fitOp(&OpCounts::add);
  cost.formula.mul = fitOp(&OpCounts::mul);
  cost.formula.div = fitOp(&OpCounts::div);
  cost.formula.sqrt = fitOp(&OpCounts::sqrt);
  cost.formula.cmp = fitOp(&OpCounts::cmp);
  return cost;
}

}  // namespace trajlab
