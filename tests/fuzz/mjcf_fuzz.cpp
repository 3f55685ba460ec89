// Fuzz target `mjcf`: the bytes as a scenario file with --set overrides (scenario_input.h; seeds
// and dictionary on robot.dynamics and servo; overrides alone apply to the paper example as
// TrajLab saves it, every key written), turned into the MuJoCo model as `simulate` and
// trajlab-ctl-sim do (SimModel: scaraMjcf, then MuJoCo's loader), and when its run is short, the
// scenario's own method simulated on it (simulateServo). MuJoCo's errors must come back as
// trajlab::Error (core/sim/mujoco_handlers.h), never an abort or an exit.

#include "fuzz/scenario_input.h"
#include "pipeline/plan_result.h"
#include "scenario/scenario_file.h"
#include "sim/servo_simulation.h"

namespace {

// The most MuJoCo steps a run simulated here may take (limits::kMaxSimulationSteps is 40 s of
// work; a fuzz input gets a few milliseconds).
constexpr double kMaxFuzzSteps = 2e4;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace trajlab;
  static const std::string paperExampleText = scenarioToJson(paperExample());
  fuzz::ScenarioInput input = fuzz::scenarioInput(data, size);
  if (input.text.empty()) input.text = paperExampleText;
  try {
    const Scenario scenario = parseScenario(input.text, "fuzz.json", input.overrides);
    SimModel model(scenario);
    if (!planningProblems(scenario).empty()) return 0;
    const PreparedScenario prepared = prepare(scenario);
    if (prepared.knots.duration() / simulationTimestep(scenario) > kMaxFuzzSteps) return 0;
    simulateServo(model, prepared, planMethod(prepared));
  } catch (const Error&) {
  }
  return 0;
}
