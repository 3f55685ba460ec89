#include "path/path_piece.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace trajlab {

std::string arcRadiusProblem(const Vec2& from, const PathPiece& piece) {
  const double startRadius = (from - piece.center).norm();
  const double endRadius = (piece.end - piece.center).norm();
  const std::string rule = "an arc's end must lie on the circle of its start (radii within " +
                           fmt(kArcRadiusTolerance) + " m or " + fmt(kArcRadiusTolerance) +
                           " of the radius)";
  if (!(startRadius > 0))
    return "its start is its centre (" + fmt(piece.center.x()) + ", " + fmt(piece.center.y()) +
           "): an arc needs a radius";
  const double tolerance = kArcRadiusTolerance * std::max(1.0, startRadius);
  if (!(std::abs(endRadius - startRadius) <= tolerance))
    return "its end is " + fmtBeside(endRadius, startRadius) + " m from the centre, its start " +
           fmtBeside(startRadius, endRadius) + " m: " + rule;
  return "";
}

}  // namespace trajlab
