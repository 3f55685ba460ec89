#pragma once
// The paper's Table 2 measures of one planned trajectory, per joint, in SI units (rad, m, s).
// Two path-error definitions, clearly apart: time-synchronous (the paper's: the desired point moves
// along the path with arc length piecewise linear in time through the knot times) and geometric
// (the distance to the nearest path point).

#include <array>
#include <optional>
#include <vector>

#include "metrics/rate_limits.h"
#include "plan/joint_knot.h"

namespace trajlab {

struct ErrorStats {
  double max = 0;   // largest value over the servo samples
  double mean = 0;  // time average over the servo samples
};

// A velocity jump: an acceleration impulse Δv·δ(t − t).
struct Impulse {
  double t = 0;   // when [s]
  double dv = 0;  // jump v(t+) − v(t−) [rad/s]; the robot is at rest before t_0 and after t_n
};

struct JointMetrics {
  ErrorStats pathError;            // time-synchronous |q_j(t) − IK(p_d(t))_j| [rad]
  ErrorStats geometricPathError;   // |q_j(t) − IK(nearest path point to FK(q(t)))_j| [rad]
  double maxVel = 0;               // max |q̇_j| over the pieces (exact extreme) [rad/s]
  double meanVel = 0;              // time average of |q̇_j| over the servo samples [rad/s]
  double maxAcc = 0;               // max |q̈_j| of the finite part, left limits included [rad/s²]
  double meanAcc = 0;              // time average of |q̈_j| (finite part) [rad/s²]
  double meanAccInclImpulses = 0;  // meanAcc + Σ|Δv| / duration (the paper's column) [rad/s²]
  std::vector<Impulse> impulses;   // velocity jumps, in time order (all when Metrics::listed)
  long impulseCount = 0;           // velocity jumps, always counted
  double maxJerk = 0;              // max |d³q_j/dt³| of the finite part [rad/s³]
  // How far q_j leaves the robot's joint limits [lo, hi] (robot.joint_limits_deg) over the
  // pieces, exact; 0 within [rad].
  double limitExcess = 0;
};

// One joint against one of its rate limits (robot.limits), over the whole plan.
struct LimitCheck {
  int joint = 0;  // 0 is θ1
  RateKind kind = RateKind::Velocity;
  double limit = 0;    // [rad/s^order]
  double largest = 0;  // the largest |d^order q / dt^order| of the finite part [rad/s^order]
  // An impulse in this derivative: a velocity jump (acceleration and jerk) or an acceleration
  // jump (jerk), at a knot or at the ends against rest. It exceeds any limit (`largest` stays
  // the finite part's).
  bool impulse = false;
  // The first time the value rises above the limit (by more than kLimitTolerance of it), or the
  // first impulse, whichever comes first [s]; none: the plan keeps the limit.
  std::optional<double> firstExceeded;

  bool exceeded() const { return firstExceeded.has_value(); }
};

// A value counts as above its limit beyond limit · (1 + kLimitTolerance): a plan time-scaled to
// meet a limit exactly keeps it despite rounding.
constexpr double kLimitTolerance = 1e-9;

// Smoothness reached at a knot: C0 (position only), C1 (and velocity), C2 (and acceleration).
enum class Continuity { C0 = 0, C1 = 1, C2 = 2 };

struct Metrics {
  double duration = 0;                 // t_n − t_0 [s]
  ErrorStats cartesianError;           // time-synchronous |FK(q(t)) − p_d(t)| [m]
  ErrorStats geometricCartesianError;  // distance from FK(q(t)) to the path [m]
  std::array<JointMetrics, kJoints> joints;
  // At every knot P_0 … P_n, the weaker of the two joints; at the ends against rest outside (all
  // when listed).
  std::vector<Continuity> continuity;
  std::array<long, 3> continuityCount{};  // knots at C0, C1 and C2, always counted
  // Whether `continuity` and every joint's `impulses` list every knot and jump; a long path
  // measured on-line keeps the counts alone (limits::kMaxListedKnots), and the lists stay empty.
  bool listed = true;
  // Every joint and kind the scenario limits, kind by kind (velocity first), θ1 before θ2; empty
  // when it limits none.
  std::vector<LimitCheck> limitChecks;
};

// How many limit checks the plan exceeds.
long limitsExceededCount(const Metrics& m);

const char* continuityName(Continuity c);  // "C0", "C1", "C2"

}  // namespace trajlab
