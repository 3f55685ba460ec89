#pragma once
// A sweep: one scenario key varied over evenly spaced values, every chosen method compared at each
// (`trajlab-cli sweep`). Each value is the scenario loaded with `--set KEY=value`
// (tune/swept_key.h) and each row is exactly what `compare --json --set KEY=value` prints for the
// method.
// The whole of nlohmann/json.hpp, not json_fwd.hpp: a SweepResult holds its rows by value and is
// copied (a Qt signal's argument, the window's last sweep), which needs the complete type.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/cancel_token.h"
#include "common/limits.h"
#include "plan/method_id.h"

namespace trajlab {

struct Scenario;

struct SweepSpec {
  std::string key;                // the scenario key path, as --set writes it ("knots.s")
  double from = 0;                // the first value A, in the key's unit (finite)
  double to = 0;                  // the last value B (finite); below A, the sweep runs downwards
  int steps = 0;                  // how many values: 2 … limits::kMaxSweepSteps
  std::vector<Method> methods{};  // compared at every value, in this order (at least one)
  double maxWork = limits::kMaxTuneWork;  // knots and samples in all (tune/tune_work.h)
};

// One method's rows, one per value.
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
};

// Hears (values done, values in all) after each value.
using SweepProgress = std::function<void(int done, int total)>;

// The values of a sweep: value i = lerp(A, B, i / (steps − 1)), the first exactly A and the last
// exactly B; for an integer key each rounded half away from zero, duplicates kept (knots.segments
// from 2 to 4 in 5 steps: 2, 3, 3, 4, 4; every value is planned, so rows line up with the linear
// grid). Throws Error as sweep() does for bad steps or ends.
std::vector<double> sweepValues(const SweepSpec& spec, bool integer);

// Runs the sweep on `base` (left as it is), `source` naming it in messages (the file name). Throws
// Error before any value is planned: "sweep steps = 1 must be an integer from 2 to 1001",
// "knots.s from nan to 5: the ends must be finite numbers", "a sweep needs at least one method",
// what SweptKey refuses the key for (probed at A), and a sweep whose work, estimated from its ends,
// is beyond limits::kMaxTuneWork (tune/tune_work.h). A value the scenario or a method refuses,
// or whose work would take the sweep past that limit, is a row {"error": message}, not a throw.
// `token` is checked before each value (throws Cancelled once cancelled: no value is planned after
// that) and hears the fraction done after each one, as `progress` hears (done, total).
SweepResult sweep(const Scenario& base, const std::string& source, const SweepSpec& spec,
                  const SweepProgress& progress = {}, const CancelToken* token = nullptr);

// {"param": KEY, "values": [...], "methods": [{"id", "name", "rows": [ROW or {"error": …}, …]}]},
// integer keys' values as JSON integers.
nlohmann::ordered_json sweepJson(const SweepResult& result);

}  // namespace trajlab
