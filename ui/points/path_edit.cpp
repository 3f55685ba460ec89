#include "points/path_edit.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "points/table_text.h"
#include "scenario/scenario_file.h"
#include "shared/display_units.h"

namespace trajlab {

namespace {

// The source name parseScenario puts in front of every message (taken off again).
const std::string kSource = "points";

}  // namespace

std::string numberJson(double value) {
  return nlohmann::json(value).dump();
}

std::string cellJson(const QString& text, double perSi) {
  if (const auto value = cellValue(text)) return numberJson(*value / perSi);
  return nlohmann::json(text.toStdString()).dump();
}

std::string arrayJson(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "[" : ",") + item;
  return out.empty() ? "[]" : out + "]";
}

CheckedEdit checkPathEdit(const Scenario& current, const std::vector<PathSetting>& settings) {
  std::vector<std::string> overrides;
  for (const PathSetting& s : settings) overrides.push_back(s.key + "=" + s.json);
  CheckedEdit edit{current, {}};
  try {
    edit.scenario.path = parseScenario(scenarioToJson(current), kSource, overrides).path;
  } catch (const ScenarioError& e) {
    // The first problem the edit brings, else the scenario's own first (why it cannot be taken).
    const std::vector<std::string> before = checkScenario(current);
    std::vector<std::string> problems;
    for (std::string problem : e.problems())
      problems.push_back(problem.rfind(kSource + ": ", 0) == 0 ? problem.substr(kSource.size() + 2)
                                                               : problem);
    if (problems.empty()) problems.push_back(e.what());
    const auto isNew = [&](const std::string& p) {
      return std::find(before.begin(), before.end(), p) == before.end();
    };
    const auto first = std::find_if(problems.begin(), problems.end(), isNew);
    edit.problem = inDisplayUnits(first != problems.end() ? *first : problems.front());
  }
  return edit;
}

}  // namespace trajlab
