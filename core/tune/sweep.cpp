#include "tune/sweep.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/limits.h"
#include "plan/method_info.h"
#include "tune/metric_path.h"
#include "tune/swept_key.h"
#include "tune/tune_work.h"
#include "tune/value_rows.h"

namespace trajlab {

namespace {

// The checks on one key's range that need no scenario; `steps` names its count in messages.
void checkAxis(const SweepAxis& axis, const std::string& steps) {
  if (axis.steps < 2 || axis.steps > limits::kMaxSweepSteps)
    throw Error("sweep " + steps + " = " + std::to_string(axis.steps) + " " +
                integerRangeRule(2, limits::kMaxSweepSteps));
  if (!std::isfinite(axis.from) || !std::isfinite(axis.to))
    throw Error(axis.key + " from " + fmt(axis.from) + " to " + fmt(axis.to) +
                ": the ends must be finite numbers");
}

SweepAxis firstAxis(const SweepSpec& spec) {
  return {spec.key, spec.from, spec.to, spec.steps};
}

// The checks on the spec that need no scenario.
void checkSpec(const SweepSpec& spec) {
  checkAxis(firstAxis(spec), "steps");
  if (spec.second) {
    checkAxis(*spec.second, "steps2");
    if (spec.second->key == spec.key)
      throw Error(spec.key + " is swept twice: --param2 must name another key than --param");
  }
  if (spec.methods.empty()) throw Error("a sweep needs at least one method");
}

// "knots.s from 1 to 5".
std::string rangeText(const SweepAxis& axis) {
  return axis.key + " from " + fmt(axis.from) + " to " + fmt(axis.to);
}

}  // namespace

std::vector<double> sweepValues(const SweepAxis& axis, bool integer) {
  std::vector<double> values;
  for (int i = 0; i < axis.steps; ++i) {
    const double v = std::lerp(axis.from, axis.to, static_cast<double>(i) / (axis.steps - 1));
    values.push_back(integer ? std::round(v) + 0.0 : v);
  }
  return values;
}

std::vector<double> sweepValues(const SweepSpec& spec, bool integer) {
  checkSpec(spec);
  return sweepValues(firstAxis(spec), integer);
}

SweepResult sweep(const Scenario& base, const std::string& source, const SweepSpec& spec,
                  const SweepProgress& progress, const CancelToken* token) {
  checkSpec(spec);
  const SweptKey key(base, source, spec.key, spec.from);
  SweepResult result{spec.key, key.integer(), sweepValues(spec, key.integer()), {}};
  for (Method m : spec.methods) result.methods.push_back({m, {}});
  const int methods = static_cast<int>(spec.methods.size());
  std::optional<SweptKey> key2;
  if (spec.second) {
    key2.emplace(base, source, spec.second->key, spec.second->from);
    result.key2 = spec.second->key;
    result.integer2 = key2->integer();
    result.values2 = sweepValues(*spec.second, key2->integer());
  }
  // Bounded from the ends of one key, or the four corners of two.
  TuneWork work = [&] {
    if (!key2)
      return TuneWork("sweep of " + rangeText(firstAxis(spec)), key, spec.from, spec.to, spec.steps,
                      methods, spec.maxWork);
    std::vector<TunePoint> corners;
    for (const double a : {spec.from, spec.to})
      for (const double b : {spec.second->from, spec.second->to})
        corners.push_back({key2->heldWith(key, a), b});
    return TuneWork("sweep of " + rangeText(firstAxis(spec)) + " and " + rangeText(*spec.second),
                    corners, {spec.steps, spec.second->steps}, methods, spec.maxWork);
  }();

  // Value after value (point after point, the second key's values along each of the first's),
  // the token checked in between.
  const int columns = key2 ? static_cast<int>(result.values2.size()) : 1;
  const int total = static_cast<int>(result.values.size()) * columns;
  int done = 0;
  for (const double a : result.values) {
    const std::optional<SweptKey> along =
        key2 ? std::optional<SweptKey>(key2->heldWith(key, a)) : std::nullopt;
    for (int j = 0; j < columns; ++j) {
      if (token) token->check();
      const std::vector<nlohmann::ordered_json> rows =
          along ? rowsAt(*along, result.values2[j], spec.methods, &work)
                : rowsAt(key, a, spec.methods, &work);
      for (size_t m = 0; m < rows.size(); ++m) result.methods[m].rows.push_back(rows[m]);
      ++done;
      if (token) token->report(static_cast<double>(done) / total);
      if (progress) progress(done, total);
    }
  }
  return result;
}

std::optional<SweepMinimum> sweepMinimum(const SweepResult& result, size_t m,
                                         const std::string& metric) {
  std::optional<SweepMinimum> best;
  const size_t columns = result.twoKeys() ? result.values2.size() : 1;
  for (size_t i = 0; i < result.values.size(); ++i)
    for (size_t j = 0; j < columns; ++j) {
      const nlohmann::ordered_json& row = result.row(m, i, j);
      if (row.contains("error")) continue;
      try {
        const double v = metricValue(row, metric);
        if (std::isfinite(v) && (!best || v < best->value)) best = SweepMinimum{i, j, v};
      } catch (const Error&) {
        // No such number in this row: passed over.
      }
    }
  return best;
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
  if (!result.twoKeys()) return {{"param", result.key}, {"values", values}, {"methods", methods}};
  // Two keys: each method's rows as a [values][values2] grid.
  json values2 = json::array();
  for (double v : result.values2) values2.push_back(keyValueJson(v, result.integer2));
  for (size_t m = 0; m < result.methods.size(); ++m) {
    json grid = json::array();
    for (size_t i = 0; i < result.values.size(); ++i) {
      json line = json::array();
      for (size_t j = 0; j < result.values2.size(); ++j) line.push_back(result.row(m, i, j));
      grid.push_back(std::move(line));
    }
    methods[m]["rows"] = std::move(grid);
  }
  return {{"param", result.key},
          {"values", values},
          {"param2", result.key2},
          {"values2", values2},
          {"methods", methods}};
}

}  // namespace trajlab
