#pragma once
// One planned method run on the simulated SCARA the way the paper's controller ran it: every servo
// period the set-point is updated from the plan's sample (sample-and-hold), optionally in whole
// encoder pulses; in every MuJoCo step a joint PD servo with velocity (and optional acceleration)
// feed-forward computes the motor torques, clamped to the torque limits; MuJoCo integrates.
//
//   τ_j = kp_j (q_c − q_m) + kd_j (v·q̇_c − q̇) [+ (M(q) q̈_c + c(q, q̇))_j]     |τ_j| ≤ τmax_j
//
// with q_c, q̇_c, q̈_c the held set-point, q_m the measured position (both rounded to whole pulses
// when servo.pulses_per_rad > 0), v = 1 with velocity feed-forward (else 0), and M, c the model's
// joint-space inertia (armature included) and Coriolis/centrifugal forces at the current state.

#include <array>
#include <vector>

#include "common/cancel_token.h"
#include "common/vec2.h"
#include "metrics/metrics.h"
#include "pipeline/plan_result.h"
#include "scenario/sim_checks.h"
#include "sim/sim_model.h"

namespace trajlab {

struct PreparedScenario;

// One servo sample of the simulated motion, at the plan's sample time. The commanded velocity and
// acceleration are the plan's sample itself (PlanResult::samples, same index); the commanded angle
// differs from it only by the pulse quantisation.
struct TrackedSample {
  double t = 0;                        // [s]
  Joints qCommanded = Joints::Zero();  // set-point held from t on, after quantisation [rad]
  Joints q = Joints::Zero();           // actual joint angles [rad]
  Joints dq = Joints::Zero();          // actual joint velocities [rad/s]
  Joints ddq = Joints::Zero();         // actual accelerations in the step from t (qacc) [rad/s²]
  Joints torque = Joints::Zero();      // motor torque at the joint in the step from t [N·m]
  std::array<bool, 2> saturated{};  // the torque was clamped in some step from t to the next sample
  Vec2 tool = Vec2::Zero();         // actual tool point FK(q) [m]
};

// How the actual motion differs from the planned one, per joint.
struct TrackingStats {
  Joints maxError = Joints::Zero();   // max |q_actual − q_planned| over the samples [rad]
  Joints rmsError = Joints::Zero();   // root mean square of q_actual − q_planned [rad]
  Joints maxTorque = Joints::Zero();  // max |τ| [N·m]
  bool saturated = false;             // a torque limit was reached
};

struct SimulationResult {
  std::vector<TrackedSample> samples;  // one per planned sample
  Metrics tracked;                     // Table 2 of the actual motion (sampledMotionMetrics)
  TrackingStats tracking;
  double timestep = 0;  // MuJoCo timestep used: servo period / whole steps per period [s]
  long long steps = 0;  // MuJoCo steps taken
};

// Simulates `plan` (planned on `prepared`) on `sim`, whose state and timestep it overwrites: the
// robot starts at rest at the first sample. It takes at most limits::kMaxSimulationSteps steps
// (prepare() refuses a scenario that would take more: checkSimulationSteps). Throws Error when the
// simulation diverges (naming the time and what to lower).
// With a token, it is checked every 1024 servo samples (throws Cancelled once cancelled).
SimulationResult simulateServo(SimModel& sim, const PreparedScenario& prepared,
                               const PlanResult& plan, const CancelToken* token = nullptr);

}  // namespace trajlab
