#pragma once
// What the scenario and mjcf targets plan of an input, bounded so that one input costs
// milliseconds: a plan of at most kMaxFuzzSamples servo samples, and a deviation spec searched
// once, within kFuzzSearch (TrajLab's own limits allow 10⁶ samples per plan and a search of
// 5·10⁶ samples, seconds per input under the fuzzer's instrumentation; a deviation input once cost
// two searches, planningProblems' and prepare's, of ~100 ms each).

#include <optional>

#include "common/error.h"
#include "knots/knot_stream.h"
#include "pipeline/knots_for_accuracy.h"
#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"
#include "scenario/scenario.h"

namespace trajlab::fuzz {

// The most servo samples one plan of a fuzz input may take (a deviation search plans up to ~20).
inline constexpr double kMaxFuzzSamples = 5'000;
// The deviation search of a fuzz input: its scan stops after 5 000 samples and knots, its
// doubling at 1 000 segments (then at most 10 doublings and 10 bisections).
inline constexpr DeviationSearchBudget kFuzzSearch{5e3, 1'000};

// The servo samples a plan of `scenario` takes, from its knot times alone (KnotPlacement: no IK,
// no planning); a deviation spec at the most segments kFuzzSearch tries (in timing mode
// segment_time the longest). Throws Error for what planning refuses.
inline double plannedSamples(const Scenario& scenario) {
  KnotSpec knots = scenario.knots;
  if (knots.mode == KnotSpec::Mode::Deviation) {
    knots.mode = KnotSpec::Mode::Segments;
    knots.segments = kFuzzSearch.maxSegments;
  }
  const Path path = scenario.path.build();
  const KnotPlacement placement(path, knots);
  double duration = 0;
  for (int k = 1; k <= placement.segments(); ++k)
    duration += placement.duration(k, scenario.timing);
  return duration / scenario.servoPeriod;
}

// `scenario` as prepare() takes it from a fuzz input: a deviation spec resolved as resolveKnots
// resolves it, within kFuzzSearch; nothing when validate refuses it (planningProblems) or its plan
// exceeds kMaxFuzzSamples. Throws Error as the search does.
inline std::optional<Scenario> boundedPlan(const Scenario& scenario) {
  Scenario resolved = scenario;
  if (scenario.knots.mode == KnotSpec::Mode::Deviation) {
    // What the size cannot be told of (a bad path or timing) the search itself refuses.
    try {
      if (plannedSamples(scenario) > kMaxFuzzSamples) return std::nullopt;
    } catch (const Error&) {
    }
    resolved.knots.mode = KnotSpec::Mode::Segments;
    resolved.knots.segments = knotsForAccuracy(scenario, nullptr, kFuzzSearch).n;
  }
  if (!planningProblems(resolved).empty() || plannedSamples(resolved) > kMaxFuzzSamples)
    return std::nullopt;
  return resolved;
}

}  // namespace trajlab::fuzz
