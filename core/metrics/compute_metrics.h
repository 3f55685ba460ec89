#pragma once
// Computes the Table 2 metrics of one trajectory on its prepared scenario.

#include <vector>

#include "eval/sample.h"
#include "eval/trajectory.h"
#include "joint_path/joint_path.h"
#include "knots/knot_set.h"
#include "metrics/metrics.h"

namespace trajlab {

// What a trajectory is measured against: the path, its joint values, the knots and the
// time-synchronous desired motion at the servo times (PreparedScenario::desired()).
struct DesiredMotion {
  const Path& path;
  const JointPath& jointPath;
  const KnotSet& knots;
  const Reference& reference;
};

// `samples` are the trajectory's servo samples (sampleTrajectory); maxima come from the pieces.
Metrics computeMetrics(const DesiredMotion& desired, const Trajectory& trajectory,
                       const std::vector<Sample>& samples);

// The same measures of a motion known only by its samples (a simulated or measured one: `samples`
// at the reference's times, q̈ finite): path errors and means as computeMetrics; the maxima of
// |q̇|, |q̈| over the samples (no pieces to take exact extremes from) and of |Δq̈| / Δt between
// neighbouring samples for the jerk; no impulses (the velocity of an integrated motion is
// continuous), so meanAccInclImpulses = meanAcc, and C1 at every knot (velocity continuous, the
// acceleration of a sampled servo jumps every period).
Metrics sampledMotionMetrics(const DesiredMotion& desired, const std::vector<Sample>& samples);

// Tolerances below which a jump counts as continuous: velocity [rad/s], acceleration [rad/s²].
constexpr double kVelocityJumpTolerance = 1e-9;
constexpr double kAccelerationJumpTolerance = 1e-7;

}  // namespace trajlab
