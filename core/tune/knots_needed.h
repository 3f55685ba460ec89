#pragma once
// Knots needed per method for the same accuracy: for one tolerance on the maximum Cartesian path
// error (time-synchronous or geometric), the segment count n each method needs on a scenario's
// path, its end segments s times shorter (the scenario's knots.s). Each method's n is
// knotsForAccuracy (pipeline/knots_for_accuracy.h) on the scenario with its knots set to the
// deviation spec {tolerance, s, error} and its method set to that method.

#include <optional>
#include <string>
#include <vector>

#include "common/cancel_token.h"
#include "pipeline/knot_search.h"
#include "plan/method_id.h"

namespace trajlab {

struct Scenario;

struct AccuracyGoal {
  double toleranceCm = 0.1;  // the largest maximum Cartesian path error allowed, > 0 [cm]
  KnotSpec::ErrorKind error = KnotSpec::ErrorKind::TimeSynchronous;  // which error it bounds
};

// One method's answer.
struct MethodKnots {
  Method method{};
  std::optional<KnotSearch> search;  // n, the errors at n and n − 1, whether n is the smallest
  std::string error;                 // why the method cannot meet the goal here, else empty
};

// The scenario `base` (any knots mode: its s is kept) with its knots set to the deviation spec of
// `goal`, in which knotsForAccuracy searches for the scenario's own method.
Scenario accuracyScenario(const Scenario& base, const AccuracyGoal& goal);

// Every method of `methods`, in that order. A method that cannot meet the goal (a tolerance no n
// reaches, a candidate n that cannot be planned, a scenario the method refuses) gets the core's
// message in `error`, not a throw; a goal no method can take throws Error as the scenario file
// refuses it ("knots.tolerance_cm = 0 must be positive [cm]"). With a token: it is checked before
// every candidate n (throws Cancelled) and hears the fraction of methods done after each one.
std::vector<MethodKnots> knotsNeeded(const Scenario& base, const AccuracyGoal& goal,
                                     const std::vector<Method>& methods,
                                     const CancelToken* token = nullptr);

}  // namespace trajlab
