#pragma once
// What the methods do at one value of a swept key: their `compare --json` rows, each exactly as
// `trajlab-cli compare SCENARIO --json --set KEY=value` prints it, without id and name.

#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "plan/method_id.h"
#include "tune/swept_key.h"
#include "tune/tune_work.h"

namespace trajlab {

// One row per method, in the order of `methods`: the method's metrics (io/comparison_file.h:
// metricsJson) when it plans; {"error": message} when it cannot run at this value (the message
// compare prints), when its metrics hold a number that is not finite (the message a file writer
// gives), or when the scenario itself is refused at this value (then every method gets the
// message `compare --set KEY=value` exits with, the file named in front). Other exceptions
// (Cancelled, memory exhausted) propagate.
// With `work`, the value's work is counted there first (TuneWork::spend): beyond its limit every
// method gets that message.
std::vector<nlohmann::ordered_json> rowsAt(const SweptKey& key, double value,
                                           const std::vector<Method>& methods,
                                           TuneWork* work = nullptr);

}  // namespace trajlab
