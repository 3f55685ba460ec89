#include "tune/metric_path.h"

#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/message_text.h"
#include "io/comparison_file.h"
#include "metrics/metric_columns.h"

namespace trajlab {

using json = nlohmann::ordered_json;

namespace {

// At most this many known paths are named in a message, then "…".
constexpr size_t kShownPaths = 3;

// The paths of every number below `node` (at `path`), in order, into `out`.
void numberPaths(const json& node, const std::string& path, std::vector<std::string>& out) {
  const auto below = [&](const std::string& part) {
    return path.empty() ? part : path + "." + part;
  };
  if (node.is_number()) {
    out.push_back(path);
  } else if (node.is_object()) {
    for (const auto& [key, item] : node.items())
      if (key != "impulses") numberPaths(item, below(key), out);
  } else if (node.is_array()) {
    for (size_t i = 0; i < node.size(); ++i) numberPaths(node[i], below(std::to_string(i)), out);
  }
}

// The last part of a path ("joints.1.max_acc_deg_s2" → "max_acc_deg_s2").
std::string lastPart(const std::string& path) {
  const size_t dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

// "a, b, c, …": the first kShownPaths of `paths`, "…" when there are more.
std::string shortList(const std::vector<std::string>& paths) {
  std::string text;
  for (size_t i = 0; i < paths.size() && i < kShownPaths; ++i) text += (i ? ", " : "") + paths[i];
  return paths.size() > kShownPaths ? text + ", …" : text;
}

// The unknown-metric error, naming a few known paths: those that end like `path`, else the
// Cartesian path errors.
Error unknownMetric(const std::string& path) {
  std::vector<std::string> alike, pathErrors;
  for (const std::string& known : knownMetrics()) {
    if (lastPart(known) == lastPart(path)) alike.push_back(known);
    if (known.find("path_error_cm") != std::string::npos) pathErrors.push_back(known);
  }
  return Error("unknown metric '" + printable(path) +
               "' (known: " + shortList(alike.empty() ? pathErrors : alike) + ")");
}

// The value at `path` in a row, checked: a number, or Error naming what is there instead.
const json& numberAt(const json& row, const std::string& path) {
  const json* node = findKeyPath(row, path);
  if (!node) throw unknownMetric(path);
  if (node->is_number()) return *node;
  std::vector<std::string> inside;
  numberPaths(*node, path, inside);
  throw Error(
      "metric '" + printable(path) + "' is not a number: it " +
      (inside.empty() ? "is " + printable(node->dump(), 40) : "holds " + shortList(inside)));
}

// A row as metricsJson writes it, with no values: the form every row has, with the rate-limit
// columns a scenario with robot.limits adds (one limit met, so that the fit is a number).
const json& formRow() {
  static const json row = [] {
    Metrics m;
    m.limitChecks.push_back({0, RateKind::Velocity, 1, 1, false, {}});
    return metricsJson(m);
  }();
  return row;
}

}  // namespace

const json* findKeyPath(const json& root, const std::string& path) {
  const json* node = &root;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? dot : dot - start);
    if (part.empty()) return nullptr;
    // An index: digits, on an array (compared as text, so that no length overflows).
    if (node->is_array() && part.find_first_not_of("0123456789") == std::string::npos) {
      const std::string digits =
          part.substr(std::min(part.find_first_not_of('0'), part.size() - 1));
      const std::string size = std::to_string(node->size());
      if (digits.size() > size.size() || (digits.size() == size.size() && digits >= size))
        return nullptr;
      node = &(*node)[std::stoul(digits)];
    } else if (node->is_object() && node->contains(part)) {
      node = &(*node)[part];
    } else {
      return nullptr;
    }
    if (dot == std::string::npos) return node;
    start = dot + 1;
  }
}

const std::vector<std::string>& knownMetrics() {
  static const std::vector<std::string> paths = [] {
    std::vector<std::string> out;
    numberPaths(formRow(), "", out);
    return out;
  }();
  return paths;
}

void checkMetric(const std::string& path) {
  numberAt(formRow(), path);
}

std::string metricUnit(const std::string& path) {
  // The path with each index part as the column's "#" ("joints.1.max_acc_deg_s2" →
  // "joints.#.max_acc_deg_s2").
  std::string pattern;
  size_t start = 0;
  while (start <= path.size()) {
    const size_t dot = std::min(path.find('.', start), path.size());
    const std::string part = path.substr(start, dot - start);
    const bool index = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
    pattern += (start ? "." : "") + (index ? std::string("#") : part);
    start = dot + 1;
  }
  for (const MetricColumn& column : metricColumns())
    if (column.key == pattern) return std::string(column.unit);
  return "";
}

double metricValue(const json& row, const std::string& path) {
  checkMetric(path);
  // A rate-limit metric where the scenario sets no limits; a fit no time scale makes is ∞.
  const json* node = findKeyPath(row, path);
  if (!node)
    throw Error("metric '" + printable(path) +
                "' is in a row only when the scenario sets robot.limits (velocity_deg_s, "
                "acceleration_deg_s2 or jerk_deg_s3)");
  if (node->is_null()) return std::numeric_limits<double>::infinity();
  return numberAt(row, path).get<double>();
}

}  // namespace trajlab
