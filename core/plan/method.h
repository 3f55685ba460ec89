#pragma once
// The planning methods TrajLab offers: the paper's, plus a block spline of any size and the offline
// global spline. This list is the only place that names them all; everything TrajLab knows about a
// method is its descriptor (plan/method_info.h, the table in method.cpp), and the rest of the code
// reads the descriptor instead of naming methods. Include it only where a method is named.

#include "plan/method_id.h"

namespace trajlab {

// A method's identity; its position means nothing (the wire code is the descriptor's).
enum class Method : std::uint8_t {
  Linear,                 // linear interpolation
  Cubic,                  // 3-3…3
  CubicQuarticEnds,       // 4-3…4
  Overlapped,             // 3-2(3)…3
  OverlappedQuarticEnds,  // 4-3-2(3)…4
  Block434,               // 4-3-4…
  Block353,               // 3-5-3…
  Lspb,                   // linear segments with parabolic blends
  Bbpb,                   // bang-bang parabolic blends (LSPB with tb = tf/2)
  LspbCubic,              // LSPB + 3-3…3
  LspbOverlapped,         // LSPB + 3-2(3)…3
  LinearCubic,            // Linear + 3-3…3
  LinearOverlapped,       // Linear + 3-2(3)…3
  SplineBlock,            // cubic spline with block size m (beyond the paper)
  GlobalSpline,           // offline clamped cubic spline through all knots (the baseline)
};

}  // namespace trajlab
