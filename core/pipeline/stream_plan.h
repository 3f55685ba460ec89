#pragma once
// Planning and sampling on-line, without storing the path: the knots are made one by one from the
// scenario's path (arc length, time, IK with θ1 unwrapped), pushed into the on-line planner, and
// each finished piece is sampled at the servo grid as soon as the next one starts. Memory does not
// grow with the number of knots (but for global-spline, which holds the path by definition).
// The samples are bit for bit those of prepare() + planMethod() on the same scenario.

#include <functional>
#include <optional>
#include <ostream>

#include "pipeline/plan_result.h"

namespace trajlab {

// The knots of a scenario one at a time, as buildKnots makes them (same arithmetic, same bits).
class KnotStream {
 public:
  // Throws Error as buildKnots does for bad knot or timing settings.
  KnotStream(const Path& path, const KnotSpec& spec, const TimingSpec& timing);

  int segments() const { return n_; }  // n
  double endTime() const { return endTime_; }  // t_n [s]
  // Arc length s_k [m] and time t_k [s] of knot k, for k = 0, 1, … in order (each call the next k).
  struct Place {
    double arcLength = 0;  // [m]
    double time = 0;       // [s]
  };
  Place next();
  void restart();  // back to knot 0

 private:
  double arcLength(int k) const;
  double duration(double length) const;  // segment duration [s] for a segment length [m]

  const Path& path_;
  KnotSpec spec_;
  TimingSpec timing_;
  int n_ = 0;
  double d_ = 0, end_ = 0;      // interior and end segment lengths (Segments mode) [m]
  double totalLength_ = 0;      // Σ segment lengths, as segmentDurations adds them [m]
  double endTime_ = 0;          // t_n [s]
  int k_ = 0;                   // next knot
  double previousArc_ = 0, time_ = 0;
};

struct StreamSummary {
  int segments = 0;   // n
  long pieces = 0;    // pieces planned
  long samples = 0;   // servo samples produced
};

// Plans `scenario` with its own method (or `method`) on-line and hands every servo sample to
// `onSample` in time order (Sample::desired is not computed: zero). Throws Error as prepare() and
// planMethod() do.
StreamSummary streamPlan(const Scenario& scenario, std::optional<Method> method,
                         const std::function<void(const Sample&)>& onSample);

// streamPlan writing the trajectory CSV (the columns and numbers of trajectoryCsv) to `out` row by
// row as the samples come.
StreamSummary streamTrajectoryCsv(const Scenario& scenario, std::optional<Method> method,
                                  std::ostream& out);

}  // namespace trajlab
