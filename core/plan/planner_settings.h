#pragma once
// What a user tunes about the planner (scenario key "planner") and its checks.

#include <optional>
#include <string>

#include "plan/method_id.h"

namespace trajlab {

// The method a scenario plans when it names none: Linear + 3-2(3)…3, the paper's proposal.
Method defaultMethod();

// What a user tunes about the planner (scenario key "planner").
struct PlannerSettings {
  Method method = defaultMethod();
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
