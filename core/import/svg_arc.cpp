#include "import/svg_arc.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace trajlab {

CenterArc arcCenter(const Vec2& from, const Vec2& to, double rx, double ry, double rotationDeg,
                    bool largeArc, bool sweep) {
  rx = std::abs(rx);
  ry = std::abs(ry);
  const double phi = degToRad(rotationDeg);
  Eigen::Matrix2d rotation;
  rotation << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
  // F.6.5.1: the midpoint difference in the ellipse's axes.
  const Vec2 d = rotation.transpose() * ((from - to) / 2);
  // F.6.6.2: radii scaled up when the ends are too far apart for them.
  const double lambda = d.x() * d.x() / (rx * rx) + d.y() * d.y() / (ry * ry);
  if (lambda > 1) {
    rx *= std::sqrt(lambda);
    ry *= std::sqrt(lambda);
  }
  // F.6.5.2: the centre in the ellipse's axes.
  const double rx2 = rx * rx, ry2 = ry * ry, x2 = d.x() * d.x(), y2 = d.y() * d.y();
  double coefficient =
      std::sqrt(std::max(0.0, (rx2 * ry2 - rx2 * y2 - ry2 * x2) / (rx2 * y2 + ry2 * x2)));
  if (largeArc == sweep) coefficient = -coefficient;
  const Vec2 c = coefficient * Vec2(rx * d.y() / ry, -ry * d.x() / rx);
  // F.6.5.3 to F.6.5.6: the centre, the start angle and the sweep.
  CenterArc arc;
  arc.center = rotation * c + (from + to) / 2;
  arc.axes = rotation * Vec2(rx, ry).asDiagonal();
  const Vec2 u((d.x() - c.x()) / rx, (d.y() - c.y()) / ry);
  const Vec2 v((-d.x() - c.x()) / rx, (-d.y() - c.y()) / ry);
  arc.theta1 = std::atan2(u.y(), u.x());
  double delta = std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
  if (!sweep && delta > 0) delta -= 2 * std::numbers::pi;
  if (sweep && delta < 0) delta += 2 * std::numbers::pi;
  arc.sweep = delta;
  return arc;
}

}  // namespace trajlab
