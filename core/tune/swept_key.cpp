#include "tune/swept_key.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "io/number_text.h"
#include "scenario/scenario.h"
#include "scenario/scenario_file.h"
#include "scenario/strict_json.h"
#include "tune/metric_path.h"

namespace trajlab {

SweptKey::SweptKey(const Scenario& base, std::string source, std::string key, double probe)
    : text_(scenarioToJson(base)), source_(std::move(source)), key_(std::move(key)) {
  // The kind from the value the saved scenario holds.
  const Json saved = parseStrictJson(text_);
  if (const Json* value = findKeyPath(saved, key_)) {
    if (!value->is_number())
      throw Error(key_ + " = " + shownJson(*value) + ": the swept key must be a number");
    integer_ = value->is_number_integer();
    return;
  }
  // Not saved: whatever --set makes of it at the probe value.
  scenarioAt(probe);
}

double SweptKey::valueAt(double value) const {
  return integer_ ? std::round(value) + 0.0 : value;
}

std::string SweptKey::valueText(double value) const {
  if (!integer_) return exactNumber(value);
  // Every digit of the rounded value (a double beyond 2^63 included: --set then refuses it as
  // out of range, or as not an integer beyond JSON's integers, as it would the typed value).
  char buf[400];
  std::snprintf(buf, sizeof buf, "%.0f", valueAt(value));
  return buf;
}

std::optional<double> savedKeyValue(const Scenario& scenario, const std::string& key) {
  const Json saved = parseStrictJson(scenarioToJson(scenario));
  const Json* value = findKeyPath(saved, key);
  if (!value || !value->is_number()) return std::nullopt;
  return value->get<double>();
}

nlohmann::ordered_json keyValueJson(double value, bool integer) {
  if (integer && std::abs(value) < 9e15) return static_cast<long long>(value);
  return value;
}

std::string keyValueText(double value, bool integer) {
  return keyValueJson(value, integer).dump();
}

Scenario SweptKey::scenarioAt(double value) const {
  std::vector<std::string> sets = held_;
  sets.push_back(key_ + "=" + valueText(value));
  return parseScenario(text_, source_, sets);
}

std::string SweptKey::pointText(double value) const {
  return heldText_ + key_ + " = " + valueText(value);
}

SweptKey SweptKey::heldWith(const SweptKey& other, double value) const {
  SweptKey held = *this;
  held.held_ = other.held_;
  held.held_.push_back(other.key_ + "=" + other.valueText(value));
  held.held_.insert(held.held_.end(), held_.begin(), held_.end());
  held.heldText_ = other.pointText(value) + ", " + heldText_;
  return held;
}

}  // namespace trajlab
