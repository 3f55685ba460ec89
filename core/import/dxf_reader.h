#pragma once
// DXF drawings, read through dxflib (ASCII DXF; checked first by checkDxfGroups): LINE, ARC,
// CIRCLE, LWPOLYLINE and POLYLINE (bulges as arcs: the included angle 4·atan(bulge),
// counter-clockwise for a positive bulge; the closed flag closes them) of the ENTITIES section,
// in the XY plane (an extrusion of (0, 0, −1) mirrors x, as CAD writes mirrored arcs); blocks and
// every other entity are not drawn. Entities are joined into sub-paths by chainParts, within
// kDxfJoinTolerance; each sub-path's `where` names its first entity: "LINE (handle 2F, line 12)".
//
// Units (ImportOptions::scale = 0): $INSUNITS (in, ft, mm, cm, m, µm, …); unset or 0
// (unitless): millimetres, as CAD drawings of parts mostly are. A scale > 0 is the metres per
// drawing unit. Frame: the drawing's (0, 0) lands at ImportOptions::origin, y up as in DXF.
//
// Bounds: the file as readFile takes it; at most limits::kMaxPathPoints entities in ENTITIES and
// pieces in all; every point within ±limits::kMaxCoordinate m; anything dxflib throws becomes an
// Error. dxflib prints while it reads only for a HATCH edge type it does not know (a line to
// standard output) and a malformed "dxflib" version comment (to standard error).

#include <string>

#include "import/drawing.h"

namespace trajlab {

Drawing readDxf(const std::string& path, const ImportOptions& options);

// How close two entities' ends must lie to join [m] (1 µm).
constexpr double kDxfJoinTolerance = 1e-6;

}  // namespace trajlab
