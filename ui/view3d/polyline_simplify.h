#pragma once
// Fewer points for a polyline drawn in the 3D view (Douglas–Peucker): every point dropped lies
// within `tolerance` of the simplified polyline. MuJoCo draws each segment as a geom of its own
// (a draw call and its state changes), and a software GL driver keeps memory in proportion to
// the draws of its heaviest frames: a smooth trace needs a few dozen segments, not hundreds.

#include <vector>

#include "view3d/scene_marks.h"

namespace trajlab {

// The first and last points are kept, and every point farther than `tolerance` [m] from the
// chord it would be replaced by.
std::vector<Point3> simplifyPolyline(const std::vector<Point3>& points, double tolerance);

}  // namespace trajlab
