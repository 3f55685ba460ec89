#pragma once
// The metadata header of an export (trajlab-cli plan --methods, simulate --out, the window's
// Export of every shown method): what produced the file, as `key: value` fields read back by
// readCsvMeta / readJsonMeta. In a CSV, a line "# key: value" each before the column header (a
// CSV reader skips them as comments: pandas.read_csv(comment="#"), numpy.genfromtxt); in JSON,
// the object "meta" {"key": "value", …}. Fields, in order:
//   trajlab           the version (common/version.h)
//   content           what the rows are: "trajectory" or "simulation"
//   scenario          the scenario's name
//   source            where it came from (the file path, or the window's document name)
//   scenario_fnv1a64  FNV-1a (64-bit, 16 hex digits) of the scenario as saved (scenarioToJson)
//   methods           the method ids, comma-separated, in the file's order
//   knots             the scenario's knots section as compact JSON (a deviation spec resolved)
//   planner           its planner section (the methods' parameters) as compact JSON
//   servo_period      [s]
// Each value on one line (control characters shown as printable() shows them).

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <utility>
#include <vector>

#include "plan/method_id.h"

namespace trajlab {

struct Scenario;

struct ExportMeta {
  std::vector<std::pair<std::string, std::string>> fields;  // in the file's order

  // The value of `key`, empty when there is none.
  std::string value(const std::string& key) const;
  bool operator==(const ExportMeta&) const = default;
};

// The fields of an export of `methods` planned (or simulated: `content`) on `scenario`.
ExportMeta exportMeta(const Scenario& scenario, const std::string& source,
                      const std::vector<Method>& methods, const std::string& content);

// "# key: value\n" per field.
std::string metaCsvLines(const ExportMeta& meta);
// The fields of the "# key: value" lines a CSV text starts with (none when it starts otherwise).
ExportMeta readCsvMeta(const std::string& text);

// {"key": "value", …} in order.
nlohmann::ordered_json metaJson(const ExportMeta& meta);
// The fields of a JSON export's "meta" object. Throws Error when the text is not JSON or its
// "meta" is not an object of strings ("meta: expected an object of strings").
ExportMeta readJsonMeta(const std::string& text);

}  // namespace trajlab
