#pragma once
// Computes the Table 2 metrics of one trajectory on its prepared scenario.

#include <vector>

#include "metrics/metrics.h"
#include "pipeline/plan_result.h"

namespace trajlab {

// `samples` are the trajectory's servo samples (sampleTrajectory); maxima come from the pieces.
Metrics computeMetrics(const PreparedScenario& prepared, const Trajectory& trajectory,
                       const std::vector<Sample>& samples);

// Tolerances below which a jump counts as continuous: velocity [rad/s], acceleration [rad/s²].
constexpr double kVelocityJumpTolerance = 1e-9;
constexpr double kAccelerationJumpTolerance = 1e-7;

}  // namespace trajlab
