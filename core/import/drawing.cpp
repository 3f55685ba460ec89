#include "import/drawing.h"

#include <cmath>
#include <numbers>

namespace trajlab {

double subPathLength(const SubPath& path) {
  double length = 0;
  Vec2 from = path.start;
  for (const PathPiece& piece : path.pieces) {
    if (piece.kind == PathPiece::Kind::Line) {
      length += (piece.end - from).norm();
    } else {
      // The arc's sweep, in its direction, taken into (0, 2π] (end = start: a full turn).
      const Vec2 a = from - piece.center, b = piece.end - piece.center;
      double sweep = std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x());
      if (!piece.ccw) sweep = -sweep;
      sweep = std::fmod(sweep, 2 * std::numbers::pi);
      if (sweep <= 0) sweep += 2 * std::numbers::pi;
      length += a.norm() * sweep;
    }
    from = piece.end;
  }
  return length;
}

}  // namespace trajlab
