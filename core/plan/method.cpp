#include "plan/method.h"

#include "common/error.h"
#include "common/limits.h"
#include "common/message_text.h"

namespace trajlab {

// --- The descriptors: Table 2's order, then the extensions ---
// Wire codes are fixed forever (recorded streams and controllers use them): a new method takes
// the next free code, whatever its place in this list.
const std::vector<MethodInfo>& allMethods() {
  using F = PlannerFamily;
  using E = EndRule;
  static const std::vector<MethodInfo> methods = {
      {.method = Method::Linear,
       .id = "linear",
       .name = "Linear interpolation",
       .summary = "straight lines between knots; velocity jumps at every knot",
       .minSegments = 1,
       .inPaper = true,
       .wireCode = 1,
       .color = 0x444444,
       .family = F::Linear,
       .ends = E::Rest,
       .quarticEnds = false,
       .lookahead = 0,
       .blockSize = 1,
       .paperTable1 = PaperCostRow{{1, 0, 0, 0}, {}, {}},
       .paperTable2 = PaperRow{0.656, 0.240, 0.345, 0.128, 32.38, 14.86, {}, {}}},
      {.method = Method::Cubic,
       .id = "cubic",
       .name = "3-3…3",
       .summary = "cubic blocks of 2 segments; averaged velocity at block ends; C2 inside blocks",
       .minSegments = 1,
       .inPaper = true,
       .wireCode = 2,
       .color = 0x1f77b4,
       .family = F::SplineBlock,
       .ends = E::Rest,
       .quarticEnds = false,
       .lookahead = 1,
       .blockSize = 2,
       .paperTable1 = PaperCostRow{{6, 3, 0, 0}, {10, 6, 0, 0}, {1, 0, 0, 0}},
       .paperTable2 = PaperRow{0.958, 0.456, 0.207, 0.111, 44.51, 15.24, 472.37, 48.64}},
      {.method = Method::CubicQuarticEnds,
       .id = "cubic-quartic-ends",
       .name = "4-3…4",
       .summary = "3-3…3 with quartic first and last segments that start and stop at zero "
                  "acceleration",
       .minSegments = 2,
       .inPaper = true,
       .wireCode = 3,
       .color = 0x17becf,
       .family = F::SplineBlock,
       .ends = E::Rest,
       .quarticEnds = true,
       .lookahead = 1,
       .blockSize = 2,
       .paperTable1 = PaperCostRow{{6, 3, 12, 5}, {10, 6, 32, 14}, {1, 0, 6, 0}},
       .paperTable2 = PaperRow{1.971, 0.991, 0.411, 0.220, 57.84, 15.29, 607.08, 79.62}},
      {.method = Method::Overlapped,
       .id = "overlapped",
       .name = "3-2(3)…3",
       .summary = "overlapped cubic spline: every knot velocity from a cubic + quadratic window",
       .minSegments = 1,
       .inPaper = true,
       .wireCode = 4,
       .color = 0x2ca02c,
       .family = F::Overlapped,
       .ends = E::Rest,
       .quarticEnds = false,
       .lookahead = 0,
       .blockSize = 2,
       .paperTable1 = PaperCostRow{{7, 3, 0, 0}, {14, 6, 0, 0}, {4, 0, 0, 0}},
       .paperTable2 = PaperRow{1.141, 0.612, 0.211, 0.112, 42.08, 15.23, 512.91, 43.01}},
      {.method = Method::OverlappedQuarticEnds,
       .id = "overlapped-quartic-ends",
       .name = "4-3-2(3)…4",
       .summary = "3-2(3)…3 with quartic first and last segments at zero end acceleration",
       .minSegments = 2,
       .inPaper = true,
       .wireCode = 5,
       .color = 0x8c564b,
       .family = F::Overlapped,
       .ends = E::Rest,
       .quarticEnds = true,
       .lookahead = 1,
       .blockSize = 2,
       .paperTable1 = PaperCostRow{{7, 3, 14, 2}, {14, 6, 37, 8}, {4, 0, 1, 0}},
       .paperTable2 = PaperRow{2.177, 1.198, 0.566, 0.301, 57.85, 15.35, 607.08, 79.24}},
      {.method = Method::Block434,
       .id = "block-434",
       .name = "4-3-4…",
       .summary = "blocks of quartic, cubic, quartic; averaged velocity and zero acceleration at "
                  "block ends",
       .minSegments = 3,
       .inPaper = true,
       .wireCode = 6,
       .color = 0x9467bd,
       .family = F::Block434,
       .ends = E::Rest,
       .quarticEnds = false,
       .lookahead = 1,
       .blockSize = 3,
       .paperTable1 = PaperCostRow{{14, 4, 0, 0}, {23, 9, 0, 0}, {9, 0, 0, 0}},
       .paperTable2 = PaperRow{0.504, 1.453, 0.156, 0.411, 32.38, 14.83, {}, 39.41}},
      {.method = Method::Block353,
       .id = "block-353",
       .name = "3-5-3…",
       .summary = "blocks of cubic, quintic, cubic; averaged velocity and zero acceleration at "
                  "block ends",
       .minSegments = 3,
       .inPaper = true,
       .wireCode = 7,
       .color = 0xe377c2,
       .family = F::Block353,
       .ends = E::Rest,
       .quarticEnds = false,
       .lookahead = 1,
       .blockSize = 3,
       .paperTable1 = PaperCostRow{{9, 4, 0, 0}, {20, 9, 0, 0}, {2, 0, 0, 0}},
       .paperTable2 = PaperRow{1.653, 0.584, 0.487, 0.175, 32.38, 14.94, {}, 56.01}},
      {.method = Method::Lspb,
       .id = "lspb",
       .name = "LSPB",
       .summary = "linear segments with parabolic blends of tb = r·tf; averaged knot velocities",
       .minSegments = 1,
       .inPaper = true,
       .wireCode = 8,
       .color = 0xff7f0e,
       .family = F::Lspb,
       .ends = E::Rest,
       .quarticEnds = false,
       .lookahead = 1,
       .blockSize = 1,
       .tunables = {.blendRatio = true},
       .paperTable1 = PaperCostRow{{9, 2, 0, 0}, {9, 3, 0, 0}, {5, 0, 0, 0}},
       .paperTable2 = PaperRow{0.599, 0.282, 0.166, 0.066, 38.45, 15.28, 961.28, 45.66}},
      {.method = Method::Bbpb,
       .id = "bbpb",
       .name = "BBPB",
       .summary = "LSPB with tb = tf/2: two parabolas per segment",
       .minSegments = 1,
       .inPaper = true,
       .wireCode = 9,
       .color = 0xbcbd22,
       .family = F::Lspb,
       .ends = E::Rest,
       .quarticEnds = false,
       .lookahead = 1,
       .blockSize = 1,
       .fixedBlendRatio = 0.5,
       .paperTable2 = PaperRow{0.863, 0.423, 0.065, 0.035, 50.60, 15.29, 632.48, 60.10}},
      {.method = Method::LspbCubic,
       .id = "lspb+cubic",
       .name = "LSPB + 3-3…3",
       .summary = "LSPB first and last segments from and to rest, 3-3…3 between",
       .minSegments = 2,
       .inPaper = true,
       .wireCode = 10,
       .color = 0x6b8e23,
       .family = F::SplineBlock,
       .ends = E::Lspb,
       .quarticEnds = false,
       .lookahead = 1,
       .blockSize = 2,
       .tunables = {.blendRatio = true, .alpha = true},
       .paperTable2 = PaperRow{0.600, 0.282, 0.055, 0.027, 38.45, 15.29, 961.28, 45.68}},
      {.method = Method::LspbOverlapped,
       .id = "lspb+overlapped",
       .name = "LSPB + 3-2(3)…3",
       .summary = "LSPB first and last segments from and to rest, 3-2(3)…3 between",
       .minSegments = 2,
       .inPaper = true,
       .wireCode = 11,
       .color = 0x006699,
       .family = F::Overlapped,
       .ends = E::Lspb,
       .quarticEnds = false,
       .lookahead = 1,
       .blockSize = 2,
       .tunables = {.blendRatio = true, .alpha = true},
       .paperTable2 = PaperRow{0.606, 0.282, 0.047, 0.021, 38.15, 15.24, 953.64, 45.59}},
      {.method = Method::LinearCubic,
       .id = "linear+cubic",
       .name = "Linear + 3-3…3",
       .summary = "linear first and last segments (constant-velocity start and stop), 3-3…3 "
                  "between",
       .minSegments = 3,
       .inPaper = true,
       .wireCode = 12,
       .color = 0xd62728,
       .family = F::SplineBlock,
       .ends = E::Linear,
       .quarticEnds = false,
       .lookahead = 2,
       .blockSize = 2,
       .paperTable2 = PaperRow{0.195, 0.067, 0.048, 0.021, 32.38, 14.90, {}, 38.47}},
      {.method = Method::LinearOverlapped,
       .id = "linear+overlapped",
       .name = "Linear + 3-2(3)…3",
       .summary = "linear first and last segments (constant-velocity start and stop), 3-2(3)…3 "
                  "between",
       .minSegments = 3,
       .inPaper = true,
       .wireCode = 13,
       .color = 0xc41e6e,
       .family = F::Overlapped,
       .ends = E::Linear,
       .quarticEnds = false,
       .lookahead = 1,
       .blockSize = 2,
       .paperTable2 = PaperRow{0.178, 0.063, 0.044, 0.016, 32.38, 14.91, {}, 38.59}},
      {.method = Method::SplineBlock,
       .id = "spline-block",
       .name = "Spline block (m)",
       .summary = "cubic spline blocks of m segments (planner.block_size); m = 2 is 3-3…3",
       .minSegments = 1,
       .inPaper = false,
       .wireCode = 14,
       .color = 0x7f7f7f,
       .family = F::SplineBlock,
       .ends = E::Rest,
       .quarticEnds = false,
       .lookahead = 1,
       .blockSize = kTunedBlockSize},
      {.method = Method::GlobalSpline,
       .id = "global-spline",
       .name = "Global clamped spline",
       .summary = "offline clamped cubic spline through all knots, C2 everywhere",
       .minSegments = 1,
       .inPaper = false,
       .wireCode = 0,  // offline by definition: a controller cannot run it
       .color = 0x000000,
       .family = F::SplineBlock,
       .ends = E::Rest,
       .quarticEnds = false,
       .lookahead = 0,
       .blockSize = kWholePath},
  };
  return methods;
}

const MethodInfo& methodInfo(Method method) {
  for (const MethodInfo& info : allMethods())
    if (info.method == method) return info;
  throw Error("unknown planner method " + std::to_string(static_cast<int>(method)));
}

Method methodFromId(std::string_view id) {
  std::string known;
  for (const MethodInfo& info : allMethods()) {
    if (info.id == id) return info.method;
    known += (known.empty() ? "" : ", ") + std::string(info.id);
  }
  throw Error("unknown planner method '" + printable(id) + "' (known: " + known + ")");
}

std::string methodLabel(const PlannerSettings& settings) {
  const std::string name(methodInfo(settings.method).name);
  if (!methodInfo(settings.method).tunesBlockSize()) return name;
  const size_t m = name.find("(m)");
  return name.substr(0, m) + "(m = " + std::to_string(settings.blockSize) + ")" +
         name.substr(m + 3);
}

// --- Settings and knot count ---
void validateSettings(const PlannerSettings& settings) {
  const double r = settings.blendRatio;
  if (!(r > 0 && r <= 0.5))
    throw Error("planner.blend_ratio = " + fmtBeside(r, 0.5) + " is out of range (0, " +
                fmtBeside(0.5, r) + "]");
  if (const double alpha = settings.alpha.value_or(1); !(alpha > 0 && alpha <= limits::kMaxAlpha))
    throw Error("planner.alpha = " + fmtBeside(alpha, limits::kMaxAlpha) +
                " must be positive and at most " + fmtBeside(limits::kMaxAlpha, alpha) +
                " [rad/s^2]");
  if (settings.blockSize < 1 || settings.blockSize > limits::kMaxSegments)
    throw Error("planner.block_size = " + std::to_string(settings.blockSize) + " " +
                integerRangeRule(1, limits::kMaxSegments));
}

void validate(const PlannerSettings& settings, int segments) {
  validateSettings(settings);
  const MethodInfo& info = methodInfo(settings.method);
  if (segments < info.minSegments)
    throw Error("method '" + std::string(info.id) + "' needs at least " +
                std::to_string(info.minSegments) + " knot segment" +
                (info.minSegments == 1 ? "" : "s") + ", got " + std::to_string(segments));
}

}  // namespace trajlab
