#pragma once
// SVG path commands made into sub-paths in metres: each moveto and each drawing after a closepath
// starts a SubPath; lines stay lines, circular arcs (an arc whose ellipse the transform maps to a
// circle) stay arcs, Béziers and elliptical arcs are flattened into lines within the tolerance.
// Zero-length pieces are dropped; every piece is counted against the drawing's PieceBudget.

#include <string>
#include <vector>

#include "import/affine.h"
#include "import/drawing.h"
#include "import/piece_budget.h"
#include "import/svg_path_data.h"

namespace trajlab {

struct SvgOutlineContext {
  std::string file;         // for messages
  double tolerance = 1e-5;  // [m]
  PieceBudget* budget = nullptr;
};

// Appends the sub-paths of `commands` (absolute, in the element's user units), mapped by `toMetres`
// (the element's transforms and the document's units, y up), to `out`. `where` names the element:
// its sub-paths are `where`, then `where` + ", subpath 2", … Throws Error "FILE: WHERE: …" for a
// point beyond ±limits::kMaxCoordinate m, and the budget's Error.
void appendOutline(const std::vector<PathCommand>& commands, const Affine& toMetres,
                   const std::string& where, const SvgOutlineContext& context,
                   std::vector<SubPath>& out);

}  // namespace trajlab
