#pragma once
// The `d` of an SVG <path>: M/L/H/V/C/S/Q/T/A/Z, absolute and relative, with implicit repeated
// commands, read into absolute commands in user units (H and V become lines, S and T get their
// reflected control points, relative coordinates are added to the current point).

#include <cstddef>
#include <string_view>
#include <vector>

#include "common/vec2.h"

namespace trajlab {

struct PathCommand {
  enum class Kind { Move, Line, Cubic, Quadratic, Arc, Close };
  Kind kind = Kind::Move;
  Vec2 end = Vec2::Zero();  // where it ends (Close: the subpath's start)
  Vec2 c1 = Vec2::Zero();   // Cubic, Quadratic: the first control point
  Vec2 c2 = Vec2::Zero();   // Cubic: the second control point
  // Arc: radii, x axis rotation [deg] and flags, as SVG writes them.
  double rx = 0, ry = 0, rotationDeg = 0;
  bool largeArc = false, sweep = false;
};

// The commands of `d`, at most `maxCommands` of them. Throws Error with what is wrong and where:
// "unknown command 'X' at character 7", "it must begin with M or m, not 'L'", a bad number (see
// SvgNumbers), "it holds more than 100000 commands".
std::vector<PathCommand> parsePathData(std::string_view d, std::size_t maxCommands);

}  // namespace trajlab
