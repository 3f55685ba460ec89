#include "io/export_meta.h"

#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/message_text.h"
#include "common/version.h"
#include "io/number_text.h"
#include "plan/method_info.h"
#include "scenario/scenario.h"
#include "scenario/scenario_file.h"
#include "scenario/strict_json.h"

namespace trajlab {

using json = nlohmann::ordered_json;

namespace {

// FNV-1a, 64 bits, as 16 lowercase hex digits.
std::string fnv1a64(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// A value on one line, however long.
std::string oneLine(const std::string& text) {
  return printable(text, text.size() + 1);
}

constexpr const char* kPrefix = "# ";
constexpr const char* kSeparator = ": ";

}  // namespace

std::string ExportMeta::value(const std::string& key) const {
  for (const auto& [k, v] : fields)
    if (k == key) return v;
  return "";
}

ExportMeta exportMeta(const Scenario& scenario, const std::string& source,
                      const std::vector<Method>& methods, const std::string& content) {
  const std::string saved = scenarioToJson(scenario);
  const Json file = parseStrictJson(saved);
  std::string ids;
  for (const Method m : methods) ids += (ids.empty() ? "" : ",") + std::string(methodInfo(m).id);
  return {{{"trajlab", trajlabVersion()},
           {"content", content},
           {"scenario", oneLine(scenario.name)},
           {"source", oneLine(source)},
           {"scenario_fnv1a64", fnv1a64(saved)},
           {"methods", ids},
           {"knots", file.value("knots", Json::object()).dump()},
           {"planner", file.value("planner", Json::object()).dump()},
           {"servo_period", exactNumber(scenario.servoPeriod)}}};
}

std::string metaCsvLines(const ExportMeta& meta) {
  std::string text;
  for (const auto& [key, value] : meta.fields) text += kPrefix + key + kSeparator + value + "\n";
  return text;
}

ExportMeta readCsvMeta(const std::string& text) {
  ExportMeta meta;
  size_t at = 0;
  while (text.compare(at, 2, kPrefix) == 0) {
    const size_t end = std::min(text.find('\n', at), text.size());
    const std::string line = text.substr(at + 2, end - at - 2);
    const size_t split = line.find(kSeparator);
    if (split != std::string::npos)
      meta.fields.emplace_back(line.substr(0, split), line.substr(split + 2));
    at = end + 1;
    if (at >= text.size()) break;
  }
  return meta;
}

json metaJson(const ExportMeta& meta) {
  json object = json::object();
  for (const auto& [key, value] : meta.fields) object[key] = value;
  return object;
}

ExportMeta readJsonMeta(const std::string& text) {
  const Json root = parseStrictJson(text);
  const Json* object = root.is_object() && root.contains("meta") ? &root["meta"] : nullptr;
  if (!object || !object->is_object()) throw Error("meta: expected an object of strings");
  ExportMeta meta;
  for (const auto& [key, value] : object->items()) {
    if (!value.is_string()) throw Error("meta: expected an object of strings");
    meta.fields.emplace_back(key, value.get<std::string>());
  }
  return meta;
}

}  // namespace trajlab
