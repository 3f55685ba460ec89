#include "tune/knots_needed.h"

#include "common/error.h"
#include "knots/knot_stream.h"
#include "pipeline/knots_for_accuracy.h"

namespace trajlab {

Scenario accuracyScenario(const Scenario& base, const AccuracyGoal& goal) {
  Scenario scenario = base;
  scenario.knots.mode = KnotSpec::Mode::Deviation;
  scenario.knots.toleranceCm = goal.toleranceCm;
  scenario.knots.error = goal.error;
  return scenario;
}

std::vector<MethodKnots> knotsNeeded(const Scenario& base, const AccuracyGoal& goal,
                                     const std::vector<Method>& methods, const CancelToken* token) {
  Scenario scenario = accuracyScenario(base, goal);
  checkKnotSpec(scenario.knots);  // the goal itself: the same for every method
  std::vector<MethodKnots> found;
  for (Method method : methods) {
    scenario.planner.method = method;
    MethodKnots knots{method, std::nullopt, {}};
    try {
      knots.search = knotsForAccuracy(scenario, token);
    } catch (const Error& e) {
      knots.error = e.what();
    }
    found.push_back(std::move(knots));
    if (token) token->report(static_cast<double>(found.size()) / methods.size());
  }
  return found;
}

}  // namespace trajlab
