#pragma once
// The one-way data flow of TrajLab as plain values:
// scenario → knots → planner pieces → samples → metrics. The GUI, the CLI and the tests all call
// these functions; nothing else plans.

#include <optional>
#include <string>
#include <vector>

#include "common/cancel_token.h"
#include "eval/sample.h"
#include "eval/trajectory.h"
#include "metrics/compute_metrics.h"
#include "plan/planner_settings.h"
#include "robot/scara.h"

namespace trajlab {

struct PreparedScenario;

// Servo samples between two looks at a cancel token, in the stored and the on-line pipeline.
constexpr long kSamplesPerCancelCheck = 1 << 14;

// Everything TrajLab knows about one method on one scenario.
struct PlanResult {
  PlannerSettings settings;     // scenario.planner with the method in use
  Trajectory trajectory;        // the planner's pieces (empty when measured on-line)
  std::vector<Sample> samples;  // at the servo period: t_k = t_0 + k·dt, plus t_n (ditto)
  Metrics metrics;
};

// Plans, samples and measures one method (default: the scenario's own): every sample measured as
// it is made (MetricsMeter, the per-knot lists kept). Throws Error when the method cannot run on
// these knots (too few, bad settings).
// With a token, it is checked after planning and while sampling.
PlanResult planMethod(const PreparedScenario& prepared, std::optional<Method> method = {},
                      const CancelToken* token = nullptr);

// One sample of a piece at time t [s], with FK (desired point left at zero).
Sample sampleOf(const Piece<double>& piece, double t, const Scara& robot);

}  // namespace trajlab
