#pragma once
// Every method (or a chosen few) on one scenario, side by side: the data behind Table 2.

#include <optional>
#include <string>
#include <vector>

#include "common/cancel_token.h"
#include "pipeline/plan_result.h"

namespace trajlab {

struct OnlineScenario;
struct PreparedScenario;
struct Scenario;

struct MethodOutcome {
  Method method;
  std::optional<PlanResult> result;  // empty when the method cannot run here
  std::string error;                 // why not (e.g. too few knots), else empty
};

// Plans, samples and measures each method; a method that cannot run gets its error, not a throw.
// With a token: it is checked before each method (throws Cancelled once cancelled, after the
// methods under way have finished) and hears the fraction of methods done after each one.
std::vector<MethodOutcome> compareMethods(const PreparedScenario& prepared,
                                          const std::vector<Method>& methods,
                                          const CancelToken* token = nullptr);

// The same measures, each method planned, sampled and measured on-line (MetricsMeter), nothing
// stored: memory does not grow with the path. The results hold settings and metrics only (their
// trajectory and samples stay empty); the per-knot lists only up to limits::kMaxListedSegments (1
// 000) segments (Metrics::listed). The metrics equal compareMethods' on prepare(scenario) bit for
// bit. A method that plans the whole path as one block (global-spline) holds it, so it is refused
// beyond limits::kMaxStoredSegments segments, as the stored pipeline refuses every method.
// The token as compareMethods'.
std::vector<MethodOutcome> measureMethods(const OnlineScenario& online,
                                          const std::vector<Method>& methods,
                                          const CancelToken* token = nullptr);
// The checks measureMethods' scenario needs: prepareOnline(scenario, "measure the methods",
// "method").
OnlineScenario prepareMeasuring(const Scenario& scenario);

// All methods of allMethods(), in table order.
std::vector<Method> everyMethod();

}  // namespace trajlab
