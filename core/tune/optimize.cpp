#include "tune/optimize.h"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "common/error.h"
#include "plan/method_info.h"
#include "tune/metric_path.h"
#include "tune/swept_key.h"
#include "tune/tune_work.h"
#include "tune/value_rows.h"

namespace trajlab {

namespace {

// The golden ratio's inverse, (√5 − 1) / 2: how much of the bracket each step keeps.
const double kGolden = (std::sqrt(5.0) - 1) / 2;

// The method at one value of the key.
struct Evaluation {
  double value = 0;                  // the key's value
  std::optional<std::string> error;  // why the method cannot run here (then nothing below)
  double objective = 0;              // the objective metric
  std::vector<double> limits;        // each limit's metric
  double violation = 0;              // Σ max(0, metric − limit) / |limit| (|limit| = 0: 1)
  bool feasible() const { return !error && violation == 0; }
};

// Plans the method at a value, once: a value asked again is the stored evaluation.
class Evaluator {
 public:
  Evaluator(const SweptKey& key, const OptimizeSpec& spec, TuneWork& work, const CancelToken* token)
      : key_(key), spec_(spec), work_(work), token_(token) {}

  const Evaluation& at(double value) {
    const double v = key_.valueAt(value);
    if (const auto it = done_.find(v); it != done_.end()) return it->second;
    if (token_) token_->check();
    Evaluation e;
    e.value = v;
    const nlohmann::ordered_json row = rowsAt(key_, v, {spec_.method}, &work_).front();
    if (row.contains("error")) {
      e.error = row["error"].get<std::string>();
    } else {
      e.objective = metricValue(row, spec_.objective);
      for (const MetricLimit& l : spec_.limits) {
        const double m = metricValue(row, l.metric);
        e.limits.push_back(m);
        if (m > l.limit) e.violation += (m - l.limit) / (l.limit != 0 ? std::abs(l.limit) : 1.0);
      }
    }
    return done_.emplace(v, std::move(e)).first->second;
  }
  int count() const { return static_cast<int>(done_.size()); }
  // Every evaluation, by value.
  const std::map<double, Evaluation>& all() const { return done_; }

 private:
  const SweptKey& key_;
  const OptimizeSpec& spec_;
  TuneWork& work_;
  const CancelToken* token_;
  std::map<double, Evaluation> done_;
};

// Whether `a` is the better of two values in the search: meeting the limits first, then the
// smaller objective; of two that miss, the one nearer `anchor` (the best scan value), so that the
// search closes in on where the limits hold.
bool better(const Evaluation& a, const Evaluation& b, double anchor) {
  if (a.feasible() != b.feasible()) return a.feasible();
  if (a.feasible()) return a.objective < b.objective;
  return std::abs(a.value - anchor) < std::abs(b.value - anchor);
}

// "KEY from A to B".
std::string rangeText(const OptimizeSpec& spec) {
  return spec.key + " from " + fmt(spec.from) + " to " + fmt(spec.to);
}

// "m1 <= 1 and m2 <= 2".
std::string limitsText(const std::vector<MetricLimit>& limits) {
  std::string text;
  for (const MetricLimit& l : limits)
    text += (text.empty() ? "" : " and ") + l.metric + " <= " + fmt(l.limit);
  return text;
}

// The checks that need no planning.
void checkSpec(const OptimizeSpec& spec) {
  if (!std::isfinite(spec.from) || !std::isfinite(spec.to))
    throw Error(rangeText(spec) + ": the ends must be finite numbers");
  if (!(spec.from < spec.to))
    throw Error(rangeText(spec) + ": the lower end must be below the upper one");
  checkMetric(spec.objective);
  for (const MetricLimit& l : spec.limits) {
    checkMetric(l.metric);
    if (!std::isfinite(l.limit))
      throw Error("limit " + l.metric + " <= " + fmt(l.limit) +
                  ": the limit must be a finite number");
  }
}

// The values scanned first.
std::vector<double> scanValues(const OptimizeSpec& spec, bool integer) {
  std::vector<double> values;
  const auto even = [&](double lo, double hi) {
    for (int i = 0; i < kOptimizeScanValues; ++i)
      values.push_back(std::lerp(lo, hi, static_cast<double>(i) / (kOptimizeScanValues - 1)));
  };
  if (!integer) {
    even(spec.from, spec.to);
    return values;
  }
  const double lo = std::ceil(spec.from), hi = std::floor(spec.to);
  if (lo > hi) throw Error("no integer value of " + rangeText(spec));
  if (hi - lo + 1 > kOptimizeMaxIntegerScan) {
    even(lo, hi);
    for (double& v : values) v = std::round(v);
  } else {
    for (double v = lo; v <= hi; ++v) values.push_back(v);
  }
  return values;
}

// The error when no scanned value will do.
Error nothingMeets(const OptimizeSpec& spec, const Evaluator& evaluator) {
  const std::string id = "method '" + std::string(methodInfo(spec.method).id) + "'";
  const std::string tried = " (" + std::to_string(evaluator.count()) + " values tried)";
  const Evaluation* least = nullptr;
  const Evaluation* failed = nullptr;
  for (const auto& [v, e] : evaluator.all()) {
    if (e.error) {
      if (!failed) failed = &e;
    } else if (!least || e.violation < least->violation) {
      least = &e;
    }
  }
  if (!least)
    return Error(id + " cannot run at any value of " + rangeText(spec) + tried + ": " +
                 *failed->error);
  std::string values;
  for (size_t i = 0; i < spec.limits.size(); ++i)
    values += (i ? ", " : "") + spec.limits[i].metric + " = " + fmt(least->limits[i]);
  return Error("no value of " + rangeText(spec) + " meets " + limitsText(spec.limits) + " for " +
               id + tried + "; the least violating is " + spec.key + " = " + fmt(least->value) +
               ": " + values);
}

}  // namespace

OptimizeResult optimize(const Scenario& base, const std::string& source, const OptimizeSpec& spec,
                        const CancelToken* token) {
  checkSpec(spec);
  const SweptKey key(base, source, spec.key, spec.from);
  const std::vector<double> scan = scanValues(spec, key.integer());
  TuneWork work("optimize " + rangeText(spec) + " for method '" +
                    std::string(methodInfo(spec.method).id) + "'",
                key, spec.from, spec.to,
                static_cast<int>(scan.size()) + kOptimizeMaxRefineEvaluations, 1, spec.maxWork);
  Evaluator evaluator(key, spec, work, token);

  // Bracket: the scan, and its best value that meets the limits.
  int best = -1;
  for (int i = 0; i < static_cast<int>(scan.size()); ++i) {
    const Evaluation& e = evaluator.at(scan[i]);
    if (e.feasible() && (best < 0 || e.objective < evaluator.at(scan[best]).objective)) best = i;
  }
  if (best < 0) throw nothingMeets(spec, evaluator);
  const int scanned = evaluator.count();
  double lo = scan[std::max(best - 1, 0)];
  double hi = scan[std::min(best + 1, static_cast<int>(scan.size()) - 1)];
  const double anchor = scan[best];
  const auto refining = [&] { return evaluator.count() - scanned < kOptimizeMaxRefineEvaluations; };

  // Refine: golden-section search in the bracket (every integer was scanned when there were few).
  const bool exhaustive =
      key.integer() && scan.size() == static_cast<size_t>(scan.back() - scan.front() + 1);
  if (exhaustive) {
    lo = scan.front();
    hi = scan.back();
  } else if (!key.integer()) {
    const double tolerance = kOptimizeRelativeTolerance * (spec.to - spec.from);
    double c = hi - kGolden * (hi - lo), d = lo + kGolden * (hi - lo);
    const Evaluation* fc = &evaluator.at(c);
    const Evaluation* fd = &evaluator.at(d);
    while (hi - lo > tolerance && refining()) {
      if (better(*fc, *fd, anchor)) {
        hi = d, d = c, fd = fc;
        c = hi - kGolden * (hi - lo);
        fc = &evaluator.at(c);
      } else {
        lo = c, c = d, fc = fd;
        d = lo + kGolden * (hi - lo);
        fd = &evaluator.at(d);
      }
    }
  } else {
    // On integers: golden steps while the bracket holds more than 4, then each of the rest.
    while (hi - lo > 3 && refining()) {
      const double c = lo + std::round((1 - kGolden) * (hi - lo));
      const double d = std::max(lo + std::round(kGolden * (hi - lo)), c + 1);
      if (better(evaluator.at(c), evaluator.at(d), anchor))
        hi = d;
      else
        lo = c;
    }
    for (double v = lo; v <= hi && refining(); ++v) evaluator.at(v);
  }

  // The answer: the best evaluated value that meets the limits (the smallest on a tie).
  const Evaluation* answer = nullptr;
  for (const auto& [v, e] : evaluator.all())
    if (e.feasible() && (!answer || e.objective < answer->objective)) answer = &e;
  OptimizeResult result{spec.key, key.integer(),     answer->value, answer->objective,
                        {},       evaluator.count(), scanned,       lo,
                        hi};
  for (size_t i = 0; i < spec.limits.size(); ++i)
    result.limits.push_back({spec.limits[i], answer->limits[i]});
  return result;
}

nlohmann::ordered_json optimizeJson(const OptimizeResult& result) {
  using json = nlohmann::ordered_json;
  json constraints = json::array();
  for (const LimitValue& l : result.limits)
    constraints.push_back(
        {{"metric", l.limit.metric}, {"limit", l.limit.limit}, {"value", l.value}});
  return {{"param", result.key},
          {"best_value", keyValueJson(result.bestValue, result.integer)},
          {"objective", result.objective},
          {"constraints", constraints},
          {"evaluations", result.evaluations}};
}

}  // namespace trajlab
