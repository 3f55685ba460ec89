#pragma once
// A drawing read from a file (G-code, SVG, DXF, a CSV of taught points): its sub-paths as lines
// and arcs in the scenario's frame [m] (scale and origin applied), and what the file says about
// speed and times. A plain value: each reader makes one, and scenarioFromDrawing makes a scenario
// of one of its sub-paths.

#include <string>
#include <vector>

#include "path/path_piece.h"

namespace trajlab {

// One contour: a start and the pieces that follow it, end to end.
struct SubPath {
  Vec2 start = Vec2::Zero();      // [m]
  std::vector<PathPiece> pieces;  // ≥ 1
  // A taught trajectory (CSV with a t column): the time of the start and of each piece's end [s],
  // increasing; empty when the file gives none.
  std::vector<double> times;
  // Where it begins in the file, as messages name it: "line 12", "<path id="outline">", "entity 7".
  std::string where;
};

struct Drawing {
  std::vector<SubPath> paths;  // in file order, ≥ 1
  double speed = 0;            // the file's feed rate [m/s] (G-code F); 0: the file gives none
};

// How a file's numbers become metres in the scenario's frame: p_m = origin + scale · p_file.
struct ImportOptions {
  // Metres per file unit; 0: the file's own unit (G-code G20/G21, SVG's units, DXF $INSUNITS,
  // a CSV unit header); where the file names none, the format's usual unit (README "Importing").
  double scale = 0;
  Vec2 origin = Vec2::Zero();      // where the file's (0, 0) lands [m]
  double flattenTolerance = 1e-5;  // the largest distance of a flattened curve from the curve [m]
};

// The length of a sub-path: its lines' and arcs' lengths summed [m] (an arc whose end is its start
// counts a full turn).
double subPathLength(const SubPath& path);

}  // namespace trajlab
