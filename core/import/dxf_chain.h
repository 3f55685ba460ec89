#pragma once
// DXF entities joined into sub-paths: CAD draws a contour as separate LINEs and ARCs, each in
// whichever direction it was drawn. Consecutive entities whose ends meet within a tolerance join
// (the next one turned round when its end meets); others start a new sub-path.

#include <vector>

#include "import/drawing.h"

namespace trajlab {

// One entity's pieces [m]: a SubPath whose `where` names the entity.
// The sub-paths of `parts` in order: each part joins the sub-path before when its start, or its
// end (then it is reversed), lies within `tolerance` [m] of that sub-path's end; a sub-path of one
// part may be reversed for its start to meet the next part. A joined part starts exactly where
// the sub-path ended. `where` is the first part's.
std::vector<SubPath> chainParts(std::vector<SubPath> parts, double tolerance);

// The same pieces the other way round: from the last end to the start, arcs turning back.
SubPath reversed(const SubPath& path);

}  // namespace trajlab
