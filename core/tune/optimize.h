#pragma once
// The optimiser: which value of a scenario key in [A, B] minimises a metric for one method,
// subject to limits METRIC <= VALUE (`trajlab-cli optimize`). A bounded 1-D search that brackets
// before it refines: a scan of evenly spaced values, then a golden-section search in the bracket
// around the best scan value that meets the limits. Every value is the scenario loaded with
// `--set KEY=value` and the method planned on it (tune/value_rows.h), as a sweep does.

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "common/cancel_token.h"
#include "common/limits.h"
#include "plan/planner_settings.h"

namespace trajlab {

struct Scenario;

// The search's bounds.
// Values scanned first (evenly spaced from A to B, both included).
constexpr int kOptimizeScanValues = 21;
// An integer key with at most this many integers in [A, B] is scanned at every one (the answer is
// then exact, no refinement).
constexpr int kOptimizeMaxIntegerScan = 200;
// The refinement stops when its bracket is at most this fraction of B − A wide …
constexpr double kOptimizeRelativeTolerance = 1e-6;
// … or after this many evaluations beyond the scan.
constexpr int kOptimizeMaxRefineEvaluations = 60;

// A limit: the metric may be at most `limit`.
struct MetricLimit {
  std::string metric;  // a metric path (tune/metric_path.h)
  double limit = 0;    // its largest allowed value, in the metric's unit (deg, cm, s)
};

struct OptimizeSpec {
  std::string key;                              // the scenario key path ("knots.s")
  double from = 0;                              // A, the lower end (finite), key's unit
  double to = 0;                                // B, the upper end (finite, above A)
  Method method = defaultMethod();              // the method planned at every value
  std::string objective = "max_path_error_cm";  // the metric minimised
  std::vector<MetricLimit> limits{};            // every one must hold at the answer
  double maxWork = limits::kMaxTuneWork;        // knots and samples in all (tune/tune_work.h)
};

// A limit and the metric's value at the answer.
struct LimitValue {
  MetricLimit limit;  // the limit as given
  double value = 0;   // the metric at the best value, in its unit
};

struct OptimizeResult {
  std::string key;                 // the key varied
  bool integer = false;            // an integer key (searched on integers only)
  double bestValue = 0;            // the value found, in the key's unit
  double objective = 0;            // the objective metric there
  std::vector<LimitValue> limits;  // each limit with the metric's value there
  int evaluations = 0;             // values planned in all (each once)
  int scanned = 0;                 // of which scanned
  double bracketLo = 0;            // the bracket the refinement ended in (the scanned range
  double bracketHi = 0;            // when every integer was scanned)
};

// Searches. Throws Error before planning for bad ends ("knots.s from 5 to 1: the lower end must
// be below the upper one", "… the ends must be finite numbers", "no integer value of
// knots.segments from 2.2 to 2.8"), an unknown metric (tune/metric_path.h), a limit that is not
// finite, what SweptKey refuses the key for (probed at A), and a search whose work at its costlier
// end, times the scan values and refinements it may plan, is beyond limits::kMaxTuneWork
// (tune/tune_work.h; a value beyond it while searching is one the method cannot run at); after
// the scan, when the method
// runs at no scanned value ("method 'cubic' cannot run at any value of knots.segments from 1 to 2
// (2 values tried): …") or none meets the limits ("no value of knots.s from 1 to 5 meets
// joints.1.max_acc_deg_s2 <= 100 for method 'cubic' (21 values tried); the least violating is
// knots.s = 1: joints.1.max_acc_deg_s2 = 673.2", the least violating value being the one with the
// smallest sum of excesses, each relative to its limit). The answer is the best evaluated value
// that meets every limit (on a tie, the smallest). `token` is checked before each evaluation.
OptimizeResult optimize(const Scenario& base, const std::string& source, const OptimizeSpec& spec,
                        const CancelToken* token = nullptr);

// {"param", "best_value", "objective", "constraints": [{"metric", "limit", "value"}],
// "evaluations"}; an integer key's best value as a JSON integer.
nlohmann::ordered_json optimizeJson(const OptimizeResult& result);

}  // namespace trajlab
