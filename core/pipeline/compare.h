#pragma once
// Every method (or a chosen few) on one scenario, side by side: the data behind Table 2.

#include <optional>
#include <string>
#include <vector>

#include "pipeline/plan_result.h"

namespace trajlab {

struct MethodOutcome {
  Method method;
  std::optional<PlanResult> result;  // empty when the method cannot run here
  std::string error;                 // why not (e.g. too few knots), else empty
};

// Plans, samples and measures each method; a method that cannot run gets its error, not a throw.
std::vector<MethodOutcome> compareMethods(const PreparedScenario& prepared,
                                          const std::vector<Method>& methods);

// All methods of allMethods(), in table order.
std::vector<Method> everyMethod();

}  // namespace trajlab
