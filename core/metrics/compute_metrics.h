#pragma once
// The Table 2 measures of a motion known only by its samples (a simulated, measured or commanded
// one), on its prepared scenario. A planned motion is measured while it is sampled
// (metrics/metrics_meter.h).

#include <vector>

#include "eval/sample.h"
#include "joint_path/joint_path.h"
#include "knots/knot_set.h"
#include "metrics/metrics_meter.h"

namespace trajlab {

// What a trajectory is measured against: the path, its joint values, the knots and the
// time-synchronous desired motion at the servo times (PreparedScenario::desired()).
struct DesiredMotion {
  const Path& path;
  const JointPath& jointPath;
  const KnotSet& knots;
  const Reference& reference;
};

// `samples` at the reference's times, q̈ finite: path errors and means as a planned motion's
// (SampleMeter); the maxima of |q̇|, |q̈| over the samples (no pieces to take exact extremes from)
// and of |Δq̈| / Δt between neighbouring samples for the jerk; no impulses (the velocity of an
// integrated motion is continuous), so meanAccInclImpulses = meanAcc, and C1 at every knot
// (velocity continuous, the acceleration of a sampled servo jumps every period).
Metrics sampledMotionMetrics(const DesiredMotion& desired, const std::vector<Sample>& samples);

}  // namespace trajlab
