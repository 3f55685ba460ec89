#pragma once
// Knots for a given accuracy (knots.mode = "deviation"): the segment count n at which the
// scenario's own method keeps its maximum Cartesian path error (time-synchronous or geometric)
// within knots.tolerance_cm, the knots placed as Segments mode places them (the end segments s
// times shorter). Every candidate n is planned by the stored pipeline: prepare() and planMethod()
// of the scenario with the Segments spec {n, s}, sampled at its own servo period.
//
// The guarantee. n meets the tolerance (its error [m] ≤ tolerance_cm / 100), and n − 1 does not
// unless n is the method's smallest n (MethodInfo::minSegments). The search:
//   1. the full scan plans n = smallest, smallest + 1, … in turn and stops at the first n that
//      meets the tolerance: that n is the smallest that does. The scan also stops once the servo
//      samples and knots it planned reach limits::kMaxDeviationScanWork, at some N whose every
//      n ≤ N fails;
//   2. then doubling: 2N, 4N, … (the last one limits::kMaxStoredSegments) until one meets it;
//   3. then bisection between the last failing and the first passing n until they are neighbours.
// The error is not monotone in n (block methods differ with n mod 2 or 3), so an n found in 2–3
// meets the tolerance and n − 1 does not, every n ≤ N fails, and an n from N + 1 to n − 2 may meet
// the tolerance too (none when n − 1 ≤ N: n is then the smallest). KnotSearch::smallest() says
// which holds. The search plans at most the full scan's budget plus
// 2·log2(limits::kMaxStoredSegments)
// + 2 segment counts, each one bounded as every stored plan is (limits::kMaxStoredSamples).

#include "common/cancel_token.h"
#include "common/limits.h"
#include "pipeline/knot_search.h"
#include "scenario/scenario.h"

namespace trajlab {

// The search on a scenario whose knots.mode is Deviation. Throws Error for what no n changes, as
// prepare() and planMethod() say it (servo period, the path and its reach, timing, the planner's
// settings, the spec itself: "knots.tolerance_cm = 0 must be positive [cm]"); for a tolerance no n
// up to limits::kMaxStoredSegments meets: "knots.tolerance_cm = 1e-09 cannot be met: the
// time-synchronous Cartesian error of method 'linear' stays above it at every n tried up to the
// limit of 100000 segments (the smallest reached: 3.1e-08 cm, at n = 100000)"; and for a candidate
// n that cannot be planned (segments too short, too many samples), naming the tolerance, the best
// error so far and that n. With a token, it is checked before every candidate (throws Cancelled).
// `budget` bounds the search (steps 1 and 2 above); every program takes the default, TrajLab's
// limits.
struct DeviationSearchBudget {
  double scanWork = limits::kMaxDeviationScanWork;  // the full scan's servo samples and knots
  int maxSegments = limits::kMaxStoredSegments;     // the largest n tried
};
KnotSearch knotsForAccuracy(const Scenario& scenario, const CancelToken* token = nullptr,
                            const DeviationSearchBudget& budget = {});

// A scenario with its knots as every consumer takes them.
struct ResolvedKnots {
  Scenario scenario;                 // knots.mode Segments or Vertices
  std::optional<KnotSearch> search;  // what the search found, for a Deviation spec
};

// A Deviation spec replaced by the Segments spec knotsForAccuracy finds (n, the same s); any other
// spec unchanged, without planning. Resolve before changing the servo period or the method (the
// search measures the scenario's own), and once: every step after takes the resolved scenario.
ResolvedKnots resolveKnots(const Scenario& scenario, const CancelToken* token = nullptr);

}  // namespace trajlab
