#pragma once
// One piece of a compound path (lines and circular arcs joined end to end, as G-code, DXF and SVG
// describe a contour): where it ends, and for an arc its centre and direction. The piece starts
// where the one before it ends (the first where the path starts).

#include "common/vec2.h"

namespace trajlab {

struct PathPiece {
  enum class Kind { Line, Arc };
  Kind kind = Kind::Line;
  Vec2 end = Vec2::Zero();     // where the piece ends [m]
  Vec2 center = Vec2::Zero();  // Arc: the circle's centre [m]; its start and end lie on the circle
  bool ccw = true;  // Arc: counter-clockwise; an arc whose end is its start is a full turn
};

}  // namespace trajlab
