#pragma once
// The work of a sweep or an optimisation, bounded before it starts and while it runs: at each value
// every method plans and measures the scenario's knots and servo samples on-line (their count is
// known before planning: OnlineScenario::size), and a deviation spec's knot search plans its own
// (KnotSearch::work). In all at most limits::kMaxTuneWork knots and samples.
// The limit is given to the run (SweepSpec::maxWork, OptimizeSpec::maxWork).

#include <string>
#include <vector>

#include "common/limits.h"

#include "pipeline/online_scenario.h"
#include "tune/swept_key.h"

namespace trajlab {

// A point a run plans at: `key` (with the keys it holds, SweptKey::heldWith) at `value`.
struct TunePoint {
  SweptKey key;
  double value = 0;
};

class TuneWork {
 public:
  // `what` names the run in messages ("sweep of knots.segments from 2 to 1000000"); at most
  // `values` values of `key` from `from` to `to` are planned, each with `methods` methods. Throws
  // Error before anything is measured when `values` times the work at the costlier end exceeds
  // the limit: "sweep of knots.segments from 2 to 1000000: 1001 values × 15 methods × 1003175
  // knots and servo samples (at knots.segments = 1000000) is about 1.5e+10, more than the 1e+09
  // TrajLab plans in one sweep or optimisation (fewer values or methods, or a narrower range)".
  // Each end is loaded and sized as its value will be; an end the scenario refuses counts nothing.
  // `maxWork` is the limit (TrajLab's everywhere but in tests).
  TuneWork(std::string what, const SweptKey& key, double from, double to, int values, int methods,
           double maxWork = limits::kMaxTuneWork);
  // The same bound for a run over a grid: `values` its sizes ({41, 30}: 41 × 30 values), `ends`
  // the points whose costliest one bounds every point's work (a two-parameter sweep's corners):
  // "sweep of knots.s from 1 to 5 and knots.segments from 2 to 1000000: 41 × 30 values × 1003175
  // knots and samples at knots.s = 1, knots.segments = 1000000 (…) is about 1.2e+09, more than …".
  TuneWork(std::string what, const std::vector<TunePoint>& ends, const std::vector<int>& values,
           int methods, double maxWork = limits::kMaxTuneWork);

  // Before the point `point` (SweptKey::pointText: "knots.s = 2") is measured on `online`:
  // counts its work, or throws Error when it would take the run past the limit (the point, the
  // work done and the point's).
  void spend(const std::string& point, const OnlineScenario& online);

 private:
  // The work of one value's scenario: its knot search, and every method's knots and samples.
  double workOf(const OnlineScenario& online) const;

  std::string what_;
  int methods_;
  double maxWork_;
  double spent_ = 0;  // knots and samples counted so far
};

}  // namespace trajlab
