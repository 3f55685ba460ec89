#include "tune/sweep.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/limits.h"
#include "plan/method_info.h"
#include "tune/swept_key.h"
#include "tune/tune_work.h"
#include "tune/value_rows.h"

namespace trajlab {

namespace {

// The checks on the spec that need no scenario.
void checkSpec(const SweepSpec& spec) {
  if (spec.steps < 2 || spec.steps > limits::kMaxSweepSteps)
    throw Error("sweep steps = " + std::to_string(spec.steps) + " " +
                integerRangeRule(2, limits::kMaxSweepSteps));
  if (!std::isfinite(spec.from) || !std::isfinite(spec.to))
    throw Error(spec.key + " from " + fmt(spec.from) + " to " + fmt(spec.to) +
                ": the ends must be finite numbers");
  if (spec.methods.empty()) throw Error("a sweep needs at least one method");
}

}  // namespace

std::vector<double> sweepValues(const SweepSpec& spec, bool integer) {
  checkSpec(spec);
  std::vector<double> values;
  for (int i = 0; i < spec.steps; ++i) {
    const double v = std::lerp(spec.from, spec.to, static_cast<double>(i) / (spec.steps - 1));
    values.push_back(integer ? std::round(v) + 0.0 : v);
  }
  return values;
}

SweepResult sweep(const Scenario& base, const std::string& source, const SweepSpec& spec,
                  const SweepProgress& progress, const CancelToken* token) {
  checkSpec(spec);
  const SweptKey key(base, source, spec.key, spec.from);
  SweepResult result{spec.key, key.integer(), sweepValues(spec, key.integer()), {}};
  for (Method m : spec.methods) result.methods.push_back({m, {}});
  TuneWork work("sweep of " + spec.key + " from " + fmt(spec.from) + " to " + fmt(spec.to), key,
                spec.from, spec.to, spec.steps, static_cast<int>(spec.methods.size()),
                spec.maxWork);

  // Value after value, the token checked in between.
  const int total = static_cast<int>(result.values.size());
  for (int i = 0; i < total; ++i) {
    if (token) token->check();
    const std::vector<nlohmann::ordered_json> rows =
        rowsAt(key, result.values[i], spec.methods, &work);
    for (size_t m = 0; m < rows.size(); ++m) result.methods[m].rows.push_back(rows[m]);
    if (token) token->report(static_cast<double>(i + 1) / total);
    if (progress) progress(i + 1, total);
  }
  return result;
}

nlohmann::ordered_json sweepJson(const SweepResult& result) {
  using json = nlohmann::ordered_json;
  json values = json::array();
  for (double v : result.values) values.push_back(keyValueJson(v, result.integer));
  json methods = json::array();
  for (const SweptMethod& m : result.methods) {
    const MethodInfo& info = methodInfo(m.method);
    methods.push_back(
        {{"id", std::string(info.id)}, {"name", std::string(info.name)}, {"rows", m.rows}});
  }
  return {{"param", result.key}, {"values", values}, {"methods", methods}};
}

}  // namespace trajlab
