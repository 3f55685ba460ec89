#pragma once
// G-code (a LinuxCNC/RS-274 subset) as a drawing: the XY contours a program cuts.
//
// Read: G0 (rapid), G1 (line), G2/G3 (clockwise/counter-clockwise arc, centre by I/J relative to
// the start, or by R: the shorter arc for R > 0, the longer for R < 0), G17 (the XY plane, the
// only one), G20/G21 (inches/millimetres; millimetres until one is given), G90/G91 (absolute /
// incremental X and Y; I and J are always relative), F (feed [units/min]), N line numbers, S, T
// and Z (ignored: a move is taken as it projects onto XY), M0/M1/M2/M30 (M2 and M30 end the
// program), M3–M9 (ignored), comments in ( ) and after ;, a % line. Anything else is refused
// naming the file, the line and the code.
//
// Sub-paths: rapids before the first cut move the start; a rapid that moves in XY after cutting
// ends the sub-path, and the next cut starts another. Drawing::speed is the first F given, in
// m/s. Arcs whose end is not on the circle of their start are refused (arcRadiusProblem).

#include <string>

#include "import/drawing.h"

namespace trajlab {

// Reads FILE (a regular file of at most limits::kMaxInputFileBytes, file_io's readFile). Throws
// Error "FILE:LINE: what, the value and the rule".
Drawing readGcode(const std::string& file, const ImportOptions& options);
// The same from text already read; `file` names it in messages.
Drawing parseGcode(const std::string& text, const std::string& file, const ImportOptions& options);

}  // namespace trajlab
