#pragma once
// Planning and sampling on-line, without storing the path: knots are made one by one (KnotStream),
// pushed into the on-line planner, and each finished piece goes through the servo sampler as soon
// as it comes out. Memory does not grow with the number of knots (but for global-spline, which
// holds the path by definition). The samples are bit for bit those of prepare() + planMethod():
// the same knot stream, planner, sampler and sample function run in both. A stream is bounded:
// its size is known from the knot times before the first knot is made, and more than
// limits::kMaxStreamedSamples samples are refused.

#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "pipeline/online_scenario.h"
#include "pipeline/plan_result.h"

namespace trajlab {

// What a stream produced.
struct StreamSummary {
  int segments = 0;  // n
  long pieces = 0;   // pieces planned
  long samples = 0;  // servo samples produced
};

// The checks streamPlan makes before its first knot: prepareOnline's (a deviation spec resolved:
// its search plans the method at candidate n; callers that stream a deviation scenario in several
// steps resolve it once beforehand), then the planner's settings against n. Throws Error as
// prepare() and planMethod() do, and beyond limits::kMaxStreamedSamples "cannot stream to TARGET:
// servo_period = 0.001 s over a 5.74e+08 s motion gives 574000000002 samples, more than the limit
// of 10000000 samples per stream (…)", where `target` names where the samples go (the file, or
// "standard output").
StreamSize checkStream(const Scenario& scenario, std::optional<Method> method,
                       const std::string& target);

// Plans `scenario` with its own method (or `method`) on-line and hands every servo sample to
// `onSample` in time order (Sample::desired is not computed: zero). Makes checkStream's checks
// first; afterwards only what depends on each knot itself can be refused (a knot the robot cannot
// reach: Error, as prepare() says it), and whatever `onSample` throws.
StreamSummary streamPlan(const Scenario& scenario, std::optional<Method> method,
                         const std::string& target,
                         const std::function<void(const Sample&)>& onSample);

}  // namespace trajlab
