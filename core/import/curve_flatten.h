#pragma once
// Curves made into polylines within a tolerance: cubic and quadratic Béziers and elliptical arcs,
// as SVG draws them. Each appends the polyline's points after the curve's start (the last is the
// curve's end) and guarantees that every point of the curve lies within `tolerance` of the
// polyline. Each stops once `out` holds more than `maxPoints` points (the caller's piece budget
// then refuses the drawing), so that no tolerance makes unbounded work.

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "common/vec2.h"

namespace trajlab {

// Cubic Bézier p0 p1 p2 p3. Halved (de Casteljau) until each part's control points lie within
// `tolerance` of its chord: the part lies in their convex hull, and the distance to the chord is
// convex, so the whole part lies within `tolerance` of it.
void flattenCubic(const Vec2& p0, const Vec2& p1, const Vec2& p2, const Vec2& p3, double tolerance,
                  std::size_t maxPoints, std::vector<Vec2>& out);

// Quadratic Bézier p0 p1 p2 (as the cubic of the same curve).
void flattenQuadratic(const Vec2& p0, const Vec2& p1, const Vec2& p2, double tolerance,
                      std::size_t maxPoints, std::vector<Vec2>& out);

// The elliptical arc center + axes · (cos θ, sin θ) for θ from theta0 over `sweep` [rad] (negative:
// clockwise in the parameter), ending at `end` (its exact last point). In equal steps of θ: a
// chord of the unit circle over a step Δ lies within 1 − cos(Δ/2) of its arc, and `axes` stretches
// distances at most by its largest singular value σ, so Δ = 2·acos(1 − tolerance/σ) is enough.
void flattenEllipticalArc(const Vec2& center, const Eigen::Matrix2d& axes, double theta0,
                          double sweep, const Vec2& end, double tolerance, std::size_t maxPoints,
                          std::vector<Vec2>& out);

// The largest singular value of a 2×2 matrix (how far it stretches a unit vector at most).
double largestSingularValue(const Eigen::Matrix2d& m);

}  // namespace trajlab
