#pragma once
// A scenario checked for planning on-line: knots made one by one, pieces sampled as they come out,
// nothing kept that grows with the path. What the streaming planner (pipeline/stream_plan.h) and
// the on-line measuring of methods (pipeline/compare.h: measureMethods) share.

#include <optional>
#include <string>

#include "joint_path/joint_path.h"
#include "pipeline/knot_search.h"
#include "scenario/scenario.h"

namespace trajlab {

// What an on-line run will produce, known before planning.
struct StreamSize {
  int segments = 0;     // n
  double duration = 0;  // t_n [s]
  long samples = 0;     // servo samples, at most: floor(t_n / servo period) + 2
};

struct OnlineScenario {
  Scenario scenario;                     // as planned: a deviation spec resolved into Segments
  std::optional<KnotSearch> knotSearch;  // what resolved it (knots.mode = "deviation" only)
  JointPath jointPath;  // the path with its robot, checked against reach and limits everywhere
  StreamSize size;
};

// The checks prepare() makes, in its order (servo period, reach, knots, timing), then the size,
// from the knot times alone (no IK, no planning). A deviation spec is resolved first
// (resolveKnots). Throws Error as prepare() does, and beyond limits::kMaxStreamedSamples servo
// samples "cannot ACTION: servo_period = 0.001 s over a 5.74e+08 s motion gives 574000000002
// samples, more than the limit of 10000000 samples per UNIT (raise the servo period, or shorten
// the motion)", with `action` e.g. "stream to standard output" and `unit` "stream".
OnlineScenario prepareOnline(const Scenario& scenario, const std::string& action,
                             const std::string& unit);

}  // namespace trajlab
