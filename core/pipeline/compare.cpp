#include "pipeline/compare.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>

#include "common/error.h"

namespace trajlab {

namespace {

// Plans one method; an Error becomes the outcome's message.
MethodOutcome outcomeOf(const PreparedScenario& prepared, Method method,
                        const CancelToken* token) {
  MethodOutcome outcome{method, std::nullopt, ""};
  try {
    outcome.result = planMethod(prepared, method, token);
  } catch (const Error& e) {
    outcome.error = e.what();
  }
  return outcome;
}

}  // namespace

std::vector<MethodOutcome> compareMethods(const PreparedScenario& prepared,
                                          const std::vector<Method>& methods,
                                          const CancelToken* token) {
  // The methods are independent: one worker per core takes the next method not yet taken. Each
  // outcome is computed by the same code as on one thread, so the results do not depend on it.
  std::vector<MethodOutcome> outcomes(methods.size(),
                                      MethodOutcome{Method::Linear, std::nullopt, ""});
  std::atomic<size_t> next{0}, done{0};
  std::vector<std::exception_ptr> failures(
      methods.size());  // anything but an Error, rethrown below
  const auto work = [&] {
    for (size_t i = next++; i < methods.size(); i = next++) {
      try {
        if (token) token->check();
        outcomes[i] = outcomeOf(prepared, methods[i], token);
        if (token) token->report(static_cast<double>(++done) / methods.size());
      } catch (...) {
        failures[i] = std::current_exception();
      }
    }
  };
  const size_t workers =
      std::min<size_t>(methods.size(), std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> helpers;
  for (size_t w = 1; w < workers; ++w) helpers.emplace_back(work);
  work();
  for (std::thread& t : helpers) t.join();
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
  return outcomes;
}

std::vector<Method> everyMethod() {
  std::vector<Method> methods;
  for (const MethodInfo& info : allMethods()) methods.push_back(info.method);
  return methods;
}

}  // namespace trajlab
