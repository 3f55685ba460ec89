#pragma once
// The 2-link planar SCARA: link lengths, elbow branch, joint limits; forward and inverse
// kinematics, Jacobian, singularity measure and reachable workspace.

#include <array>
#include <string>
#include <vector>

#include "common/vec2.h"

namespace trajlab {

struct JointLimit {
  double lo = 0;  // lowest allowed angle [rad]
  double hi = 0;  // highest allowed angle [rad]
};

struct ScaraParams {
  double l1 = 0.294;  // upper arm length, base to elbow [m]
  double l2 = 0.362;  // forearm length, elbow to tool [m]
  int elbow = 1;      // IK branch: 1 gives θ2 ∈ [0, π], −1 gives θ2 ∈ [−π, 0]
  std::array<JointLimit, 2> limits{
      {{degToRad(-180), degToRad(180)}, {degToRad(-180), degToRad(180)}}};
};

class Scara {
 public:
  // Throws Error when a length is not in (0, limits::kMaxLinkLength], the elbow is not ±1, or a
  // limit is beyond ±limits::kMaxAngleDeg or has lo > hi.
  explicit Scara(const ScaraParams& params);

  const ScaraParams& params() const { return params_; }
  double innerRadius() const;  // |l1 − l2| [m]
  double outerRadius() const;  // l1 + l2 [m]

  // Tool point of joint angles q [rad].
  Vec2 forward(const Joints& q) const;
  // Joint angles on the configured elbow branch, θ1 the 2π representative closest to `nearTheta1`
  // (no other turn is tried: along a path, which turn θ1 is on is JointPath's choice). Throws
  // Error naming the point, the reachable radii or the limit that fails.
  Joints inverse(const Vec2& p, double nearTheta1 = 0.0) const;
  // The same without the θ1 limit, and without throwing: false with the reason when the point is
  // out of reach or needs θ2 beyond its limit.
  bool branch(const Vec2& p, double nearTheta1, Joints& q, std::string& reason) const;
  // "" when θ1 = `theta1` [rad] is within its limit, else the reason naming the point `p`.
  std::string theta1LimitReason(const Vec2& p, double theta1) const;
  // Whether some turn of θ1 reaches p within the limits: "" when it does, else the reason.
  std::string unreachableReason(const Vec2& p) const;
  bool reachable(const Vec2& p) const { return unreachableReason(p).empty(); }

  // ∂(x, y)/∂(θ1, θ2) at q.
  Eigen::Matrix2d jacobian(const Joints& q) const;
  // |det J| = l1·l2·|sin θ2| [m²]: zero at the fully stretched or folded arm.
  double manipulability(const Joints& q) const;

  // Inverse kinematics of a whole sequence, θ1 unwrapped so that consecutive solutions are
  // continuous.
  std::vector<Joints> inverseAlong(const std::vector<Vec2>& points) const;

 private:
  ScaraParams params_;
};

}  // namespace trajlab
