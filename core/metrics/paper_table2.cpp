#include "metrics/paper_table2.h"

namespace trajlab {

std::optional<PaperRow> paperTable2(Method method) {
  // Transcribed from Table 2 of the paper (Joint Θ2), row by row.
  switch (method) {
    case Method::Linear:
      return PaperRow{0.656, 0.240, 0.345, 0.128, 32.38, 14.86, {}, {}};
    case Method::Cubic:
      return PaperRow{0.958, 0.456, 0.207, 0.111, 44.51, 15.24, 472.37, 48.64};
    case Method::CubicQuarticEnds:
      return PaperRow{1.971, 0.991, 0.411, 0.220, 57.84, 15.29, 607.08, 79.62};
    case Method::Overlapped:
      return PaperRow{1.141, 0.612, 0.211, 0.112, 42.08, 15.23, 512.91, 43.01};
    case Method::OverlappedQuarticEnds:
      return PaperRow{2.177, 1.198, 0.566, 0.301, 57.85, 15.35, 607.08, 79.24};
    case Method::Lspb:
      return PaperRow{0.599, 0.282, 0.166, 0.066, 38.45, 15.28, 961.28, 45.66};
    case Method::Bbpb:
      return PaperRow{0.863, 0.423, 0.065, 0.035, 50.60, 15.29, 632.48, 60.10};
    case Method::LspbCubic:
      return PaperRow{0.600, 0.282, 0.055, 0.027, 38.45, 15.29, 961.28, 45.68};
    case Method::LspbOverlapped:
      return PaperRow{0.606, 0.282, 0.047, 0.021, 38.15, 15.24, 953.64, 45.59};
    case Method::LinearCubic:
      return PaperRow{0.195, 0.067, 0.048, 0.021, 32.38, 14.90, {}, 38.47};
    case Method::LinearOverlapped:
      return PaperRow{0.178, 0.063, 0.044, 0.016, 32.38, 14.91, {}, 38.59};
    case Method::Block434:
      return PaperRow{0.504, 1.453, 0.156, 0.411, 32.38, 14.83, {}, 39.41};
    case Method::Block353:
      return PaperRow{1.653, 0.584, 0.487, 0.175, 32.38, 14.94, {}, 56.01};
    case Method::SplineBlock:
    case Method::GlobalSpline:
      break;
  }
  return std::nullopt;
}

}  // namespace trajlab
