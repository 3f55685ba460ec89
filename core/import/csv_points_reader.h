#pragma once
// A CSV of taught points as a drawing: one sub-path of lines through the points, and with a t
// column the time of each point (a taught trajectory).
//
// Rows "x,y" or "x,y,t", comma-separated; blank lines and lines starting with # are skipped. An
// optional first row names the columns, each with an optional unit: x, y, t; x_m, x_cm, x_mm,
// x_in (and y likewise); t_s, t_ms. Without one: metres and seconds. ImportOptions::scale, when
// given, replaces the unit of x and y.

#include <string>

#include "import/drawing.h"

namespace trajlab {

// Reads FILE (a regular file of at most limits::kMaxInputFileBytes). Throws Error "FILE:LINE:
// what, the value and the rule".
Drawing readCsvPoints(const std::string& file, const ImportOptions& options);
// The same from text already read; `file` names it in messages.
Drawing parseCsvPoints(const std::string& text, const std::string& file,
                       const ImportOptions& options);

}  // namespace trajlab
