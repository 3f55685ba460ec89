#pragma once
// One piece of a compound path (lines and circular arcs joined end to end, as G-code, DXF and SVG
// describe a contour): where it ends, and for an arc its centre and direction. The piece starts
// where the one before it ends (the first where the path starts).

#include <string>

#include "common/vec2.h"

namespace trajlab {

struct PathPiece {
  enum class Kind { Line, Arc };
  Kind kind = Kind::Line;
  Vec2 end = Vec2::Zero();     // where the piece ends [m]
  Vec2 center = Vec2::Zero();  // Arc: the circle's centre [m]; its start and end lie on the circle
  bool ccw = true;  // Arc: counter-clockwise; an arc whose end is its start is a full turn

  friend bool operator==(const PathPiece& a, const PathPiece& b) {
    return a.kind == b.kind && a.end == b.end && a.center == b.center && a.ccw == b.ccw;
  }
};

// How far an arc's end may lie off the circle through its start: the two radii may differ by
// at most this, absolute [m] or relative to the start's radius, whichever is larger.
constexpr double kArcRadiusTolerance = 1e-6;
// "" when an arc from `from` ending at `piece.end` about `piece.center` has its end on the circle
// (and a radius); else the rule it breaks, with both radii in metres: "its end is 0.0102 m from
// the centre, its start 0.01 m: an arc's end must lie on the circle of its start (radii within
// 1e-06 m or 1e-06 of the radius)". The one rule of the path and of every reader.
std::string arcRadiusProblem(const Vec2& from, const PathPiece& piece);

}  // namespace trajlab
