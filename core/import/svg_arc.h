#pragma once
// An SVG elliptical arc (from, to, radii, rotation, flags) in centre form, as SVG's implementation
// notes (F.6.5, F.6.6) compute it: radii too small to reach are scaled up until they do.

#include <Eigen/Core>

#include "common/vec2.h"

namespace trajlab {

struct CenterArc {
  Vec2 center = Vec2::Zero();
  // The ellipse is center + axes · (cos θ, sin θ): rotation(φ) · diag(rx, ry).
  Eigen::Matrix2d axes = Eigen::Matrix2d::Identity();
  double theta1 = 0;  // where it starts [rad]
  double sweep = 0;   // [rad], in (−2π, 2π); positive towards +y
};

// The arc from `from` to `to` (different points, rx and ry not 0).
CenterArc arcCenter(const Vec2& from, const Vec2& to, double rx, double ry, double rotationDeg,
                    bool largeArc, bool sweep);

}  // namespace trajlab
