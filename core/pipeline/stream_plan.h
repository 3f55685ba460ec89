#pragma once
// Planning and sampling on-line, without storing the path: knots are made one by one (KnotStream),
// pushed into the on-line planner, and each finished piece goes through the servo sampler as soon
// as it comes out. Memory does not grow with the number of knots (but for global-spline, which
// holds the path by definition). The samples are bit for bit those of prepare() + planMethod():
// the same knot stream, planner, sampler and sample function run in both.

#include <functional>
#include <optional>
#include <ostream>

#include "pipeline/plan_result.h"

namespace trajlab {

struct StreamSummary {
  int segments = 0;  // n
  long pieces = 0;   // pieces planned
  long samples = 0;  // servo samples produced
};

// Plans `scenario` with its own method (or `method`) on-line and hands every servo sample to
// `onSample` in time order (Sample::desired is not computed: zero). Throws Error as prepare() and
// planMethod() do.
StreamSummary streamPlan(const Scenario& scenario, std::optional<Method> method,
                         const std::function<void(const Sample&)>& onSample);

// streamPlan writing the trajectory CSV (exactly trajectoryCsv's text) to `out` row by row.
StreamSummary streamTrajectoryCsv(const Scenario& scenario, std::optional<Method> method,
                                  std::ostream& out);

}  // namespace trajlab
