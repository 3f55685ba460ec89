#include "tune/value_rows.h"

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/message_text.h"
#include "io/comparison_file.h"
#include "io/finite_values.h"
#include "pipeline/compare.h"
#include "plan/method_info.h"

namespace trajlab {

using json = nlohmann::ordered_json;

std::vector<json> rowsAt(const SweptKey& key, double value, const std::vector<Method>& methods,
                         TuneWork* work) {
  // The scenario and what every method shares; refused, every method gets why.
  std::optional<OnlineScenario> online;
  try {
    const Scenario scenario = key.scenarioAt(value);
    try {
      online.emplace(prepareMeasuring(scenario));
    } catch (const Error& e) {
      throw Error(printable(key.source(), 200) + ": " + e.what());  // as compare names the file
    }
    if (work) work->spend(key.pointText(value), *online);
  } catch (const Error& e) {
    return std::vector<json>(methods.size(), json{{"error", e.what()}});
  }

  // Each method's row, or why it has none.
  std::vector<json> rows;
  for (const MethodOutcome& o : measureMethods(*online, methods)) {
    if (!o.result) {
      rows.push_back({{"error", o.error}});
      continue;
    }
    json row = metricsJson(o.result->metrics);
    try {
      requireFiniteJson(row, methodInfo(o.method).id);
    } catch (const Error& e) {
      row = {{"error", e.what()}};
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace trajlab
