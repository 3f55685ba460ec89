#include "plan/method.h"

#include "common/error.h"
#include "common/limits.h"
#include "common/message_text.h"

namespace trajlab {

// --- The table: Table 2's order, then the extensions ---
const std::vector<MethodInfo>& allMethods() {
  static const std::vector<MethodInfo> methods = {
      {Method::Linear, "linear", "Linear interpolation",
       "straight lines between knots; velocity jumps at every knot", 1, true},
      {Method::Cubic, "cubic", "3-3…3",
       "cubic blocks of 2 segments; averaged velocity at block ends; C2 inside blocks", 1, true},
      {Method::CubicQuarticEnds, "cubic-quartic-ends", "4-3…4",
       "3-3…3 with quartic first and last segments that start and stop at zero acceleration", 2,
       true},
      {Method::Overlapped, "overlapped", "3-2(3)…3",
       "overlapped cubic spline: every knot velocity from a cubic + quadratic window", 1, true},
      {Method::OverlappedQuarticEnds, "overlapped-quartic-ends", "4-3-2(3)…4",
       "3-2(3)…3 with quartic first and last segments at zero end acceleration", 2, true},
      {Method::Block434, "block-434", "4-3-4…",
       "blocks of quartic, cubic, quartic; averaged velocity and zero acceleration at block ends",
       3, true},
      {Method::Block353, "block-353", "3-5-3…",
       "blocks of cubic, quintic, cubic; averaged velocity and zero acceleration at block ends", 3,
       true},
      {Method::Lspb, "lspb", "LSPB",
       "linear segments with parabolic blends of tb = r·tf; averaged knot velocities", 1, true},
      {Method::Bbpb, "bbpb", "BBPB", "LSPB with tb = tf/2: two parabolas per segment", 1, true},
      {Method::LspbCubic, "lspb+cubic", "LSPB + 3-3…3",
       "LSPB first and last segments from and to rest, 3-3…3 between", 2, true},
      {Method::LspbOverlapped, "lspb+overlapped", "LSPB + 3-2(3)…3",
       "LSPB first and last segments from and to rest, 3-2(3)…3 between", 2, true},
      {Method::LinearCubic, "linear+cubic", "Linear + 3-3…3",
       "linear first and last segments (constant-velocity start and stop), 3-3…3 between", 3, true},
      {Method::LinearOverlapped, "linear+overlapped", "Linear + 3-2(3)…3",
       "linear first and last segments (constant-velocity start and stop), 3-2(3)…3 between", 3,
       true},
      {Method::SplineBlock, "spline-block", "Spline block (m)",
       "cubic spline blocks of m segments (planner.block_size); m = 2 is 3-3…3", 1, false},
      {Method::GlobalSpline, "global-spline", "Global clamped spline",
       "offline clamped cubic spline through all knots, C2 everywhere", 1, false},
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
  if (settings.method != Method::SplineBlock) return name;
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
  if (const double alpha = settings.alpha.value_or(1);
      !(alpha > 0 && alpha <= limits::kMaxAlpha))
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
