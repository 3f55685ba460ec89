#include "pipeline/compare.h"

#include "common/error.h"

namespace trajlab {

std::vector<MethodOutcome> compareMethods(const PreparedScenario& prepared,
                                          const std::vector<Method>& methods) {
  std::vector<MethodOutcome> outcomes;
  outcomes.reserve(methods.size());
  for (Method method : methods) {
    MethodOutcome outcome{method, std::nullopt, ""};
    try {
      outcome.result = planMethod(prepared, method);
    } catch (const Error& e) {
      outcome.error = e.what();
    }
    outcomes.push_back(std::move(outcome));
  }
  return outcomes;
}

std::vector<Method> everyMethod() {
  std::vector<Method> methods;
  for (const MethodInfo& info : allMethods()) methods.push_back(info.method);
  return methods;
}

}  // namespace trajlab
