#include "pipeline/compare.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>

#include "common/error.h"
#include "common/limits.h"
#include "eval/knot_sampler.h"
#include "knots/desired_cursor.h"
#include "knots/knot_stream.h"
#include "metrics/metrics_meter.h"
#include "pipeline/online_scenario.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method.h"
#include "plan/method_info.h"
#include "plan/planner_settings.h"

namespace trajlab {

namespace {

// Runs outcomeOf(i) for every method index: one worker per core takes the next index not yet
// taken. Each outcome is computed by the same code as on one thread, so the results do not depend
// on it. An Error becomes the outcome's message; anything else is rethrown after all finished.
template <class Plan>
std::vector<MethodOutcome> eachMethod(const std::vector<Method>& methods, const CancelToken* token,
                                      const Plan& plan) {
  std::vector<MethodOutcome> outcomes(methods.size(),
                                      MethodOutcome{Method::Linear, std::nullopt, ""});
  std::atomic<size_t> next{0}, done{0};
  std::vector<std::exception_ptr> failures(methods.size());
  const auto work = [&] {
    for (size_t i = next++; i < methods.size(); i = next++) {
      try {
        if (token) token->check();
        MethodOutcome& outcome = outcomes[i];
        outcome.method = methods[i];
        try {
          outcome.result = plan(methods[i]);
        } catch (const Error& e) {
          outcome.error = e.what();
        }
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

// One method planned, sampled and measured on-line: knots in, pieces and samples measured as they
// come out, nothing kept.
PlanResult measureOnline(const OnlineScenario& online, Method method, const CancelToken* token) {
  const Scenario& scenario = online.scenario;
  const int n = online.size.segments;
  PlannerSettings settings = scenario.planner;
  settings.method = method;
  KnotSampler sampler(settings, n, scenario.servoPeriod);
  if (sampler.blockSize() == 0 && n > limits::kMaxStoredSegments)
    throw Error("knots.segments = " + std::to_string(n) + ": method '" +
                std::string(methodInfo(method).id) +
                "' plans the whole path as one block and holds it, so it takes at most " +
                std::to_string(limits::kMaxStoredSegments) + " segments");

  KnotStream knots(online.jointPath, scenario.knots, scenario.timing);
  DesiredCursor desired(online.jointPath);
  MetricsMeter meter(online.jointPath, n <= limits::kMaxListedSegments,
                     scenario.robot.rateLimits());
  const Scara& robot = online.jointPath.robot();
  long samples = 0;
  const auto emit = [&](double t, const Piece<double>& piece) {
    if (token && samples++ % kSamplesPerCancelCheck == 0) token->check();
    Sample s = sampleOf(piece, t, robot);
    const DesiredState d = desired.at(t);
    s.desired = d.point;
    meter.addSample(s, d.q);
  };
  const auto onPiece = [&](const Piece<double>& piece) { meter.addPiece(piece); };
  while (!knots.done()) {
    const Knot k = knots.next();
    desired.addKnot(k.time, k.arcLength);
    meter.addKnotTime(k.time);
    sampler.push({k.time, {k.q[0], k.q[1]}}, emit, onPiece);
  }
  desired.finish();
  sampler.finish(emit, onPiece);
  return {settings, Trajectory(), {}, meter.finish()};
}

}  // namespace

std::vector<MethodOutcome> compareMethods(const PreparedScenario& prepared,
                                          const std::vector<Method>& methods,
                                          const CancelToken* token) {
  return eachMethod(methods, token,
                    [&](Method method) { return planMethod(prepared, method, token); });
}

std::vector<MethodOutcome> measureMethods(const OnlineScenario& online,
                                          const std::vector<Method>& methods,
                                          const CancelToken* token) {
  return eachMethod(methods, token,
                    [&](Method method) { return measureOnline(online, method, token); });
}

OnlineScenario prepareMeasuring(const Scenario& scenario) {
  return prepareOnline(scenario, "measure the methods", "method");
}

std::vector<Method> everyMethod() {
  std::vector<Method> methods;
  for (const MethodInfo& info : allMethods()) methods.push_back(info.method);
  return methods;
}

}  // namespace trajlab
