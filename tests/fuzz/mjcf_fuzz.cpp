// Fuzz target `mjcf`: the bytes as a scenario file with --set overrides (scenario_input.h; seeds
// and dictionary on robot.dynamics and servo; overrides alone apply to the paper example as
// TrajLab saves it, every key written), turned into the MuJoCo model as `simulate` and
// trajlab-ctl-sim do (SimModel: scaraMjcf, then MuJoCo's loader), and when its run is short, the
// scenario's own method simulated on it (simulateServo; planned within bounded_plan.h's bounds).
// MuJoCo's errors must come back as trajlab::Error (core/sim/mujoco_handlers.h), never an abort or
// an exit.

#include "fuzz/answer_cache.h"
#include "fuzz/bounded_plan.h"
#include "fuzz/scenario_input.h"
#include "pipeline/prepared_scenario.h"
#include "scenario/scenario_file.h"
#include "sim/scara_mjcf.h"
#include "sim/servo_simulation.h"

namespace {

using namespace trajlab;

// The most MuJoCo steps a run simulated here may take (limits::kMaxSimulationSteps is 40 s of
// work; a step costs ~15 µs under the instrumentation, and a fuzz input gets a few
// milliseconds: 0.25 s of motion at the default 0.5 ms timestep; seeds short-run*).
constexpr double kMaxFuzzSteps = 500;

// The model of `mjcf` (scaraMjcf's text) as SimModel::fromMjcf loads it, or its refusal thrown
// again. A load costs ~100 ms under the instrumentation (MuJoCo's 2 MB virtual file system zeroed,
// the XML compiled) and a clone ~60 ms (its 10 MB stack copied), while the MJCF holds only the
// robot, its dynamics and the timestep, which most inputs share: up to 32 models are kept (~10 MB
// each) and reused from input to input (simulateServo resets the state and sets the timestep
// first: a run does not depend on the one before).
SimModel& modelFor(const std::string& mjcf) {
  static fuzz::AnswerCache<std::string, SimModel> models(32);
  return models.answer(mjcf, [&] { return SimModel::fromMjcf(mjcf); });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string paperExampleText = scenarioToJson(paperExample());
  fuzz::ScenarioInput input = fuzz::scenarioInput(data, size);
  if (input.text.empty()) input.text = paperExampleText;
  try {
    const Scenario scenario = parseScenario(input.text, "fuzz.json", input.overrides);
    SimModel& model = modelFor(scaraMjcf(scenario));
    const std::optional<Scenario> planned = fuzz::boundedPlan(scenario);
    if (!planned) return 0;
    const PreparedScenario prepared = prepare(*planned);
    if (prepared.knots.duration() / simulationTimestep(scenario) > kMaxFuzzSteps) return 0;
    simulateServo(model, prepared, planMethod(prepared));
  } catch (const Error&) {
  }
  return 0;
}
