#include "io/comparison_file.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string_view>

#include "common/error.h"
#include "common/file_io.h"
#include "io/finite_values.h"
#include "io/number_text.h"
#include "metrics/metric_columns.h"
#include "plan/method_info.h"

namespace trajlab {

using json = nlohmann::ordered_json;

namespace {

// The place of a column's value for `joint` in `row`, made when missing: the key path's parts
// name object keys, "#" the joint's index in an array.
json& slot(json& row, std::string_view key, int joint) {
  json* node = &row;
  for (size_t start = 0; start <= key.size();) {
    const size_t dot = std::min(key.find('.', start), key.size());
    const std::string_view part = key.substr(start, dot - start);
    node = part == "#" ? &(*node)[static_cast<size_t>(joint)] : &(*node)[std::string(part)];
    start = dot + 1;
  }
  return *node;
}

// Each limit check the plan exceeds, in the limit's unit (deg/s^order).
json limitsExceededJson(const Metrics& m) {
  json list = json::array();
  for (const LimitCheck& c : m.limitChecks) {
    if (!c.exceeded()) continue;
    list.push_back({{"joint", c.joint},
                    {"kind", rateKindName(c.kind)},
                    {"largest", c.impulse ? json("impulse") : json(radToDeg(c.largest))},
                    {"limit", radToDeg(c.limit)},
                    {"unit", rateUnitDeg(c.kind)},
                    {"first_exceeded_s", *c.firstExceeded}});
  }
  return list;
}

// A list column: every velocity jump of the joint, or the continuity class at every knot (null
// when the metrics keep the counts alone), or the limits exceeded.
json listJson(const MetricColumn& column, const Metrics& m, int joint) {
  if (column.id == MetricId::LimitsExceeded) return limitsExceededJson(m);
  if (!m.listed) return json();
  json list = json::array();
  if (column.id == MetricId::Impulses)
    for (const Impulse& i : m.joints[joint].impulses)
      list.push_back({{"t", i.t}, {"dv_deg_s", radToDeg(i.dv)}});
  else
    for (Continuity c : m.continuity) list.push_back(continuityName(c));
  return list;
}

// One method's entry of the JSON file, every number checked finite.
json methodJson(const MethodOutcome& o) {
  const MethodInfo& info = methodInfo(o.method);
  json entry = {{"id", std::string(info.id)}, {"name", std::string(info.name)}};
  if (!o.result) {
    entry["error"] = o.error;
    return entry;
  }
  entry.update(metricsJson(o.result->metrics));
  requireFiniteJson(entry, info.id);
  return entry;
}

// A CSV text field: in quotes, a quote in it doubled.
std::string quotedField(std::string text) {
  for (size_t at = text.find('"'); at != std::string::npos; at = text.find('"', at + 2))
    text.insert(at, "\"");
  return "\"" + text + "\"";
}

}  // namespace

json metricsJson(const Metrics& m) {
  json entry = json::object();
  for (const MetricColumn& column : metricColumns()) {
    if (!columnApplies(column, m)) continue;
    const int joints = column.scope == MetricScope::PerJoint ? kJoints : 1;
    for (int j = 0; j < joints; ++j) {
      json& value = slot(entry, column.key, j);
      if (column.kind == MetricKind::List)
        value = listJson(column, m, j);
      else if (column.kind == MetricKind::Count)
        value = static_cast<long>(columnValue(column, m, j));
      else if (column.id == MetricId::FitTimeScale || column.id == MetricId::FitCycleTimeChange)
        value = std::isfinite(columnValue(column, m, j)) ? json(columnValue(column, m, j)) : json();
      else
        value = columnValue(column, m, j);
    }
  }
  return entry;
}

bool anyLimitChecks(const std::vector<MethodOutcome>& outcomes) {
  for (const MethodOutcome& o : outcomes)
    if (o.result && !o.result->metrics.limitChecks.empty()) return true;
  return false;
}

std::string comparisonJson(const std::vector<MethodOutcome>& outcomes) {
  json methods = json::array();
  for (const MethodOutcome& o : outcomes) methods.push_back(methodJson(o));
  return json{{"methods", methods}}.dump(2) + "\n";
}

std::string comparisonCsv(const std::vector<MethodOutcome>& outcomes) {
  // The CSV's columns, then the rate-limit ones where limits are checked.
  std::vector<MetricId> columns(std::begin(kCsvColumns), std::end(kCsvColumns));
  if (anyLimitChecks(outcomes))
    for (MetricId id : kLimitColumns)
      if (!metricColumn(id).csv.empty()) columns.push_back(id);
  std::string text = "id,name,joint";
  for (MetricId id : columns) text += "," + std::string(metricColumn(id).csv);
  text += ",error\n";
  for (const MethodOutcome& o : outcomes) {
    const MethodInfo& info = methodInfo(o.method);
    const std::string head = std::string(info.id) + "," + quotedField(std::string(info.name)) + ",";
    if (!o.result) {
      // The joint and every column empty, then the reason.
      text += head + std::string(1 + columns.size(), ',') + quotedField(o.error) + "\n";
      continue;
    }
    methodJson(o);  // every number finite (the CSV holds the same ones)
    const Metrics& m = o.result->metrics;
    for (int j = 0; j < kJoints; ++j) {
      text += head + std::to_string(j + 1);
      // An empty cell where no time scale fits.
      for (MetricId id : columns) {
        const double value = columnValue(metricColumn(id), m, j);
        text += "," + (std::isfinite(value) ? exactNumber(value) : std::string());
      }
      text += ",\n";
    }
  }
  return text;
}

void saveComparison(const std::string& file, const std::vector<MethodOutcome>& outcomes) {
  const std::string ext = fileExtension(file);
  if (ext == ".json")
    writeFileAtomically(file, comparisonJson(outcomes));
  else if (ext == ".csv")
    writeFileAtomically(file, comparisonCsv(outcomes));
  else
    throw Error(file + ": unknown comparison format '" + ext + "' (use .json or .csv)");
}

}  // namespace trajlab
