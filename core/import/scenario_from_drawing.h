#pragma once
// A scenario that follows one sub-path of an imported drawing: the base scenario's robot,
// planner, servo and knots, the sub-path as its path (a polyline when all its pieces are lines,
// a compound path otherwise), and its timing from the request, the file or the base.

#include <string>

#include "import/drawing.h"
#include "scenario/scenario.h"

namespace trajlab {

struct DrawingImport {
  std::string source;  // the file, for the scenario's name and messages
  int path = 0;        // the sub-path followed, 1-based; 0: the first
  double speed = 0;    // constant speed along the path [m/s]; 0: the file's F, else the base's
};

// The scenario; a sub-path with taught times gets knots at its vertices at those times (timing
// mode "taught") unless a speed is asked for. Throws Error listing the sub-paths
// (drawingSummary) when `path` is beyond them, and ScenarioError with every problem of the
// result, as `validate` finds them (checkScenario, then planningProblems), each beginning
// "SOURCE, sub-path K (line 4): " — a path beyond the robot's reach says so.
Scenario scenarioFromDrawing(const Drawing& drawing, const DrawingImport& request,
                             const Scenario& base = paperExample());

// What the file holds, one sub-path a line: "1: line 4, from (0.4, -0.05) m, 0.2571 m long, 3
// pieces (2 arcs)".
std::string drawingSummary(const Drawing& drawing);

}  // namespace trajlab
