#include "plan/planner_settings.h"

#include "common/error.h"
#include "common/limits.h"
#include "common/message_text.h"
#include "plan/method.h"
#include "plan/method_info.h"

namespace trajlab {

Method defaultMethod() { return Method::LinearOverlapped; }

// --- The label a method shows with its tunable ---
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
