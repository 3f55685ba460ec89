// Fuzz target `scenario`: the bytes as a scenario file with --set overrides (scenario_input.h),
// read as trajlab-cli and the window read one (parseScenario: loadScenario once the file is read),
// checked as `validate` checks it (planningProblems), and when it passes prepared as plan and
// compare prepare it (prepare), within bounded_plan.h's bounds (a deviation spec searched once, at
// most kMaxFuzzSamples servo samples per plan). What TrajLab saves must read back the same
// scenario (scenarioToJson). Bad input must end in trajlab::Error; anything else is a finding.

#include <cstdlib>

#include "fuzz/bounded_plan.h"
#include "fuzz/scenario_input.h"
#include "pipeline/prepared_scenario.h"
#include "scenario/scenario_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace trajlab;
  const fuzz::ScenarioInput input = fuzz::scenarioInput(data, size);
  try {
    const Scenario scenario = parseScenario(input.text, "fuzz.json", input.overrides);
    if (!(parseScenario(scenarioToJson(scenario), "saved.json") == scenario)) std::abort();
    if (const std::optional<Scenario> planned = fuzz::boundedPlan(scenario)) prepare(*planned);
  } catch (const Error&) {
  }
  return 0;
}
