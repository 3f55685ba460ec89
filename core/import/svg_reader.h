#pragma once
// SVG drawings: the outlines of <path> (all of `d`), <line>, <polyline>, <polygon>, <rect>
// (rounded corners as arcs), <circle> and <ellipse>, through the transforms of their groups and
// their own, in the document's units. Nothing inside <defs>, <symbol>, <clipPath>, <mask>,
// <marker>, <pattern> or <text> is drawn; <use>, styles and preserveAspectRatio are not read.
//
// Units (ImportOptions::scale = 0): the viewBox's user units become metres as width and height say
// (mm, cm, in, pt, pc, px = 1/96 in, or no unit = px), the smaller of the two ratios when they
// differ (SVG's default "meet"); without a viewBox, or without width and height, a user unit is a
// px. A scale > 0 is the metres per user unit. Frame: SVG's y points down; the drawing's
// bottom-left corner, the viewBox's (x, y + height), or without a viewBox (0, height in px), or
// without either the user origin, lands at ImportOptions::origin, with y pointing up.
//
// Curves: cubic and quadratic Béziers and elliptical arcs become lines within
// ImportOptions::flattenTolerance [m] of the curve; an arc whose ellipse is a circle once
// transformed (rx = ry under rotations, translations and uniform scales; circles; rounded corners)
// stays a circular arc. Each moveto of a path, each shape, is one SubPath, in document order; its
// `where` names the element: <path id="outline"> (line 3), or the 2nd <circle> (line 9).
//
// Bounds: the file as readFile takes it; elements nested at most limits::kMaxSvgDepth deep; at
// most limits::kMaxPathPoints pieces (flattened lines counted); every number finite; every point
// within ±limits::kMaxCoordinate m. Every error is an Error "FILE: WHERE: what, the value and the
// rule".

#include <string>

#include "import/drawing.h"

namespace trajlab {

Drawing readSvg(const std::string& path, const ImportOptions& options);

}  // namespace trajlab
