#pragma once
// A sweep: one scenario key varied over evenly spaced values, every chosen method compared at each
// (`trajlab-cli sweep`). Each value is the scenario loaded with `--set KEY=value`
// (tune/swept_key.h) and each row is exactly what `compare --json --set KEY=value` prints for the
// method. A two-parameter sweep varies a second key along every value of the first: each point is
// the scenario loaded with `--set KEY=a --set KEY2=b`, each row what compare prints with those.
// The whole of nlohmann/json.hpp, not json_fwd.hpp: a SweepResult holds its rows by value and is
// copied (a Qt signal's argument, the window's last sweep), which needs the complete type.

#include <algorithm>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/cancel_token.h"
#include "common/limits.h"
#include "plan/method_id.h"

namespace trajlab {

struct Scenario;

// The second key of a two-parameter sweep, its range and values, with the first key's rules.
struct SweepAxis {
  std::string key;  // the scenario key path, another than the first key
  double from = 0;  // the first value (finite)
  double to = 0;    // the last value (finite)
  int steps = 0;    // how many values: 2 … limits::kMaxSweepSteps
};

struct SweepSpec {
  std::string key;                // the scenario key path, as --set writes it ("knots.s")
  double from = 0;                // the first value A, in the key's unit (finite)
  double to = 0;                  // the last value B (finite); below A, the sweep runs downwards
  int steps = 0;                  // how many values: 2 … limits::kMaxSweepSteps
  std::vector<Method> methods{};  // compared at every value, in this order (at least one)
  double maxWork = limits::kMaxTuneWork;  // knots and samples in all (tune/tune_work.h)
  std::optional<SweepAxis> second{};      // the second key (none: a sweep of one key)
};

// One method's rows, one per value; for a two-parameter sweep one per point, row after row:
// rows[i · values2.size() + j] at values[i] and values2[j] (SweepResult::row).
struct SweptMethod {
  Method method;
  std::vector<nlohmann::ordered_json> rows;  // a compare --json row without id and name, or
                                             // {"error": message} (tune/value_rows.h)
};

struct SweepResult {
  std::string key;                   // the swept key path
  bool integer = false;              // an integer key: the values are rounded
  std::vector<double> values;        // in sweep order, as the scenario took them
  std::vector<SweptMethod> methods;  // in the order of SweepSpec::methods
  std::string key2{};                // the second key (empty: a sweep of one key)
  bool integer2 = false;             // an integer second key
  std::vector<double> values2{};     // its values (empty: a sweep of one key)

  bool twoKeys() const { return !key2.empty(); }
  // Method m's row at values[i] (and values2[j] for two keys).
  const nlohmann::ordered_json& row(size_t m, size_t i, size_t j = 0) const {
    return methods[m].rows[i * std::max<size_t>(values2.size(), 1) + j];
  }
};

// Hears (points done, points in all) after each value (each point for two keys).
using SweepProgress = std::function<void(int done, int total)>;

// The values of a sweep: value i = lerp(A, B, i / (steps − 1)), the first exactly A and the last
// exactly B; for an integer key each rounded half away from zero, duplicates kept (knots.segments
// from 2 to 4 in 5 steps: 2, 3, 3, 4, 4; every value is planned, so rows line up with the linear
// grid). Throws Error as sweep() does for bad steps or ends.
std::vector<double> sweepValues(const SweepSpec& spec, bool integer);
// The second key's values, as sweepValues makes the first's.
std::vector<double> sweepValues(const SweepAxis& axis, bool integer);

// Runs the sweep on `base` (left as it is), `source` naming it in messages (the file name). Throws
// Error before any value is planned: "sweep steps = 1 must be an integer from 2 to 1001",
// "knots.s from nan to 5: the ends must be finite numbers", "a sweep needs at least one method",
// what SweptKey refuses the key for (probed at A), and a sweep whose work, estimated from its ends,
// is beyond limits::kMaxTuneWork (tune/tune_work.h). A value the scenario or a method refuses,
// or whose work would take the sweep past that limit, is a row {"error": message}, not a throw.
// With a second key, the same for it ("sweep steps2 = 0 must be …", its key refused as the first
// is) and "knots.s is swept twice: --param2 must name another key than --param"; the work bound is
// values × values2 × the costliest of the four corners.
// `token` is checked before each value (throws Cancelled once cancelled: no value is planned after
// that) and hears the fraction done after each one, as `progress` hears (done, total).
SweepResult sweep(const Scenario& base, const std::string& source, const SweepSpec& spec,
                  const SweepProgress& progress = {}, const CancelToken* token = nullptr);

// Where method `m` of `result` has its smallest `metric` (tune/metric_path.h): the row indices
// (j = 0 for one key) and the value; the first in row order on a tie; rows with an error or no
// such number are passed over; none when no row has one.
struct SweepMinimum {
  size_t i = 0, j = 0;
  double value = 0;
};
std::optional<SweepMinimum> sweepMinimum(const SweepResult& result, size_t m,
                                         const std::string& metric);

// {"param": KEY, "values": [...], "methods": [{"id", "name", "rows": [ROW or {"error": …}, …]}]},
// integer keys' values as JSON integers. With two keys {"param", "values", "param2", "values2",
// "methods": [{"id", "name", "rows": [[ROW at values[i], values2[j] for each j] for each i]}]}.
nlohmann::ordered_json sweepJson(const SweepResult& result);

}  // namespace trajlab
