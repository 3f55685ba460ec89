#pragma once
// Plane points and vectors [m] and joint vectors [rad] are Eigen 2-vectors.

#include <Eigen/Core>

namespace trajlab {

using Vec2 = Eigen::Vector2d;    // Cartesian point or vector in the robot's base frame [m]
using Joints = Eigen::Vector2d;  // joint angles (θ1, θ2) [rad], or their derivatives

constexpr double kPi = 3.14159265358979323846;
constexpr double degToRad(double deg) {
  return deg * kPi / 180.0;
}
constexpr double radToDeg(double rad) {
  return rad * 180.0 / kPi;
}

}  // namespace trajlab
