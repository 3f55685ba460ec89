#pragma once
// Reading and writing scenario files (JSON). Unknown keys are errors; every problem names the file,
// the JSON path of the bad value, the value and the rule. Saving is atomic.

#include <string>
#include <vector>

#include "common/error.h"

namespace trajlab {

struct Scenario;

// Every problem found in a scenario, one message each.
class ScenarioError : public Error {
 public:
  explicit ScenarioError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

// Parses scenario JSON text; `source` (a file name) prefixes every message. Throws ScenarioError.
Scenario parseScenario(const std::string& text, const std::string& source,
                       const std::vector<std::string>& overrides = {});
// Reads a file; `overrides` are "key.path=value" settings applied before validation (--set). A
// value is JSON; bare text (not JSON) is a string only for the keys whose value is text (name,
// path.type, knots.mode, knots.error, timing.mode, planner.method) and refused elsewhere. The key
// path and the value together nest at most limits::kMaxJsonDepth deep, as a file may. An index
// into an array the file does not hold reaches into its default (robot.dynamics.link_mass.0=1
// without a dynamics block), as in the scenario as saved.
Scenario loadScenario(const std::string& file, const std::vector<std::string>& overrides = {});

// The file text (2-space indented JSON, doubles in shortest round-trip form).
std::string scenarioToJson(const Scenario& scenario);
// Atomic save (AtomicFileWriter: a short temporary beside FILE, renamed over it; the old file's
// permissions kept). Refuses a non-finite number or invalid UTF-8 text, naming the key. Throws
// Error naming the file and why.
void saveScenario(const std::string& file, const Scenario& scenario);

// Checks that go beyond the file's form: the settings are in range, the path can be built and the
// robot follows it within reach and joint limits, every knot can be made. Returns every problem
// found (empty: ok). Whether the scenario's own method fits its knot count, whether the stored
// pipeline takes its sample count, and the knots of a deviation spec (found by planning) are the
// planning checks (pipeline/plan_result.h: planningProblems), so that `compare` plans every method
// that can run.
std::vector<std::string> checkScenario(const Scenario& scenario);

}  // namespace trajlab
