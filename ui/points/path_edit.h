#pragma once
// An edit of the path as the points table makes it, checked as a scenario file is: the edit is a
// list of scenario keys with JSON values ("path.points.2.0" = 0.3, as `--set` takes them) applied
// to the scenario's own file text and read back by core/scenario, so that a bad value (text, a
// point beyond ±1000 m, a repeated point, too few points, a path out of reach) is refused with the
// message the file would get, never with rules restated here.

#include <QString>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace trajlab {

// One scenario key and its new value as JSON text: {"path.points.2.0", "0.3"}.
struct PathSetting {
  std::string key;
  std::string json;
};

// A number in SI units as JSON (shortest round trip: read back exactly).
std::string numberJson(double value);
// A cell's text as a setting's JSON value: the number it shows divided by `perSi` (display units
// per SI unit: 100 for cm), or, when it is not a finite number, the text as a JSON string, which
// the file's checks then refuse, naming it.
std::string cellJson(const QString& text, double perSi);
// JSON values as a JSON array: "[a,b]".
std::string arrayJson(const std::vector<std::string>& items);

// `current` with the path the settings give; or, in `problem` (display units, non-empty), the
// first problem the file's checks find that `current` does not have already.
struct CheckedEdit {
  Scenario scenario;
  QString problem;
};
CheckedEdit checkPathEdit(const Scenario& current, const std::vector<PathSetting>& settings);

}  // namespace trajlab
