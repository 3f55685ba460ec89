#include "robot/scara.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "common/limits.h"

namespace trajlab {

namespace {

std::string pointText(const Vec2& p) {
  return "(" + fmt(p.x()) + ", " + fmt(p.y()) + ") m";
}

std::string limitText(const JointLimit& limit) {
  return "[" + fmt(radToDeg(limit.lo)) + ", " + fmt(radToDeg(limit.hi)) + "] deg";
}

}  // namespace

Scara::Scara(const ScaraParams& params) : params_(params) {
  // Reject a robot that cannot exist before anything is computed with it.
  for (const auto& [key, length] : {std::pair{"robot.l1", params.l1}, {"robot.l2", params.l2}})
    if (!(length > 0 && length <= limits::kMaxLinkLength))
      throw Error(std::string(key) + " = " + fmtBeside(length, limits::kMaxLinkLength) +
                  " must be positive and at most " + fmtBeside(limits::kMaxLinkLength, length) +
                  " [m]");
  if (params.elbow != 1 && params.elbow != -1)
    throw Error("robot.elbow = " + std::to_string(params.elbow) + " must be 1 or -1");
  for (int j = 0; j < 2; ++j) {
    const JointLimit& lim = params.limits[j];
    const double most = degToRad(limits::kMaxAngleDeg);
    if (!(std::abs(lim.lo) <= most && std::abs(lim.hi) <= most)) {
      // Each limit with the digits that tell it from the bound.
      const auto shown = [](double rad) {
        return fmtBeside(radToDeg(rad), std::copysign(limits::kMaxAngleDeg, rad));
      };
      throw Error("robot.joint_limits_deg[" + std::to_string(j) + "] = [" + shown(lim.lo) + ", " +
                  shown(lim.hi) + "] deg: limits must lie within ±" +
                  fmt(limits::kMaxAngleDeg) + " deg");
    }
    if (!(lim.lo <= lim.hi))
      throw Error("robot.joint_limits_deg[" + std::to_string(j) + "] = " + limitText(lim) +
                  ": the lower limit must not exceed the upper one");
  }
}

double Scara::innerRadius() const {
  return std::abs(params_.l1 - params_.l2);
}
double Scara::outerRadius() const {
  return params_.l1 + params_.l2;
}

Vec2 Scara::forward(const Joints& q) const {
  const double a = q[0], b = q[0] + q[1];
  return {params_.l1 * std::cos(a) + params_.l2 * std::cos(b),
          params_.l1 * std::sin(a) + params_.l2 * std::sin(b)};
}

bool Scara::branch(const Vec2& p, double nearTheta1, Joints& q, std::string& reason) const {
  const double l1 = params_.l1, l2 = params_.l2;
  const double r = p.norm();

  // Radial reach: the annulus |l1 − l2| ≤ r ≤ l1 + l2 (with a little rounding slack).
  const double slack = 1e-12 * (l1 + l2);
  if (!(r <= outerRadius() + slack && r >= innerRadius() - slack)) {
    reason = "point " + pointText(p) + " is at radius " + fmt(r) + " m, outside the reachable " +
             "annulus " + fmt(innerRadius()) + " m ≤ r ≤ " + fmt(outerRadius()) + " m";
    return false;
  }

  // Elbow angle on the chosen branch, from the law of cosines; its sine from the cosine (no
  // sin/cos of the angle needed below).
  double c2 = (r * r - l1 * l1 - l2 * l2) / (2 * l1 * l2);
  c2 = std::clamp(c2, -1.0, 1.0);
  const double theta2 = params_.elbow * std::acos(c2);
  const double s2 = params_.elbow * std::sqrt(1 - c2 * c2);
  const JointLimit& lim2 = params_.limits[1];
  if (theta2 < lim2.lo || theta2 > lim2.hi) {
    reason = "point " + pointText(p) + " needs θ2 = " + fmt(radToDeg(theta2)) +
             " deg, outside the joint 2 limit " + limitText(lim2);
    return false;
  }

  // Shoulder angle, the 2π representative closest to nearTheta1.
  // θ1 = atan2(y, x) − atan2(k2, k1), as one atan2 of the rotated point.
  const double k1 = l1 + l2 * c2, k2 = l2 * s2;
  double theta1 = std::atan2(p.y() * k1 - p.x() * k2, p.x() * k1 + p.y() * k2);
  theta1 += 2 * kPi * std::round((nearTheta1 - theta1) / (2 * kPi));
  q = {theta1, theta2};
  return true;
}

std::string Scara::theta1LimitReason(const Vec2& p, double theta1) const {
  const JointLimit& lim1 = params_.limits[0];
  if (theta1 >= lim1.lo && theta1 <= lim1.hi) return "";
  return "point " + pointText(p) + " needs θ1 = " + fmt(radToDeg(theta1)) +
         " deg, outside the joint 1 limit " + limitText(lim1);
}

Joints Scara::inverse(const Vec2& p, double nearTheta1) const {
  Joints q;
  std::string reason;
  if (!branch(p, nearTheta1, q, reason)) throw Error(reason);
  reason = theta1LimitReason(p, q[0]);
  if (!reason.empty()) throw Error(reason);
  return q;
}

std::string Scara::unreachableReason(const Vec2& p) const {
  // Reachable when some turn of θ1 lies within its limit.
  Joints q;
  std::string reason;
  if (!branch(p, 0.0, q, reason)) return reason;
  const JointLimit& lim1 = params_.limits[0];
  const double lowest = q[0] + 2 * kPi * std::ceil((lim1.lo - q[0]) / (2 * kPi));
  return lowest <= lim1.hi ? "" : theta1LimitReason(p, q[0]);
}

Eigen::Matrix2d Scara::jacobian(const Joints& q) const {
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const double s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);
  Eigen::Matrix2d j;
  j << -params_.l1 * s1 - params_.l2 * s12, -params_.l2 * s12,  //
      params_.l1 * c1 + params_.l2 * c12, params_.l2 * c12;
  return j;
}

double Scara::manipulability(const Joints& q) const {
  return params_.l1 * params_.l2 * std::abs(std::sin(q[1]));
}

std::vector<Joints> Scara::inverseAlong(const std::vector<Vec2>& points) const {
  std::vector<Joints> q;
  q.reserve(points.size());
  double near = 0.0;
  for (const Vec2& p : points) {
    q.push_back(inverse(p, near));
    near = q.back()[0];
  }
  return q;
}

}  // namespace trajlab
