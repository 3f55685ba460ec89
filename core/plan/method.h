#pragma once
// The planning methods TrajLab offers: the paper's, plus a block spline of any size and the offline
// global spline. A method is chosen by its id (files, CLI) and shown by its paper notation (GUI).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace trajlab {

enum class Method {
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

struct MethodInfo {
  Method method;
  std::string_view id;       // "lspb+cubic"
  std::string_view name;     // the paper's notation, "LSPB + 3-3…3"
  std::string_view summary;  // one line for tooltips and --help
  int minSegments;           // fewest knot segments n the method accepts
  bool inPaper;              // false for spline-block and global-spline
};

// Every method, in the order of the paper's Table 2 followed by the extensions.
const std::vector<MethodInfo>& allMethods();
const MethodInfo& methodInfo(Method method);
// Throws Error "unknown planner method 'x' (known: linear, cubic, …)".
Method methodFromId(std::string_view id);

// What a user tunes about the planner (scenario key "planner").
struct PlannerSettings {
  Method method = Method::LinearOverlapped;
  double blendRatio = 0.25;  // r = tb/tf of the LSPB family, in (0, 0.5]
  std::optional<double>
      alpha;  // start/stop acceleration of the LSPB ends of the mixed methods [rad/s²], > 0
  int blockSize = 2;  // m of spline-block, ≥ 1
};

// The method's name with its tunable filled in where the name has one: "Spline block (m = 3)".
std::string methodLabel(const PlannerSettings& settings);

// Throws Error naming the bad setting, its value and its range:
//   "planner.blend_ratio = 0.7 is out of range (0, 0.5]", "planner.block_size = 0 must be at least
//   1", "planner.alpha = -1 must be positive [rad/s^2]". Every setting is checked, whatever the
//   method.
void validateSettings(const PlannerSettings& settings);
// validateSettings, then the knot segment count n against the method's minimum:
//   "method 'block-434' needs at least 3 knot segments, got 2".
void validate(const PlannerSettings& settings, int segments);

}  // namespace trajlab
