// trajlab-cli validate: ok, or every problem found in a scenario.

#include "cli/command.h"
#include "common/message_text.h"
#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"
#include "scenario/scenario.h"
#include "scenario/scenario_file.h"

namespace trajlab::cli {

namespace {

int runValidate(const Args& args, std::ostream& out, std::ostream& err) {
  // The file's own checks, then those of planning it (plan, compare and the window make both):
  // ok means it plans.
  std::vector<std::string> problems;
  try {
    const Scenario scenario = scenarioArgument(args);
    for (const std::string& problem : planningProblems(scenario))
      problems.push_back(printable(args.positional[0], 200) + ": " + problem);
    if (problems.empty()) {
      out << printable(args.positional[0], 200) << ": ok (" << printable(scenario.name, 200)
          << ")\n";
      return kOk;
    }
  } catch (const ScenarioError& e) {
    problems = e.problems();
  }
  for (const auto& problem : problems) err << problem << "\n";
  err << problems.size() << " problem" << (problems.size() == 1 ? "" : "s") << " found\n";
  return kBadInput;
}

}  // namespace

Command validateCommand() {
  return {"validate",
          "check a scenario file: ok, or every problem found",
          "usage: trajlab-cli validate SCENARIO [--set key.path=value]...\n\n"
          "Reads SCENARIO and checks its form (types, unknown keys) and meaning (ranges,\n"
          "a path the robot follows within reach and joint limits, enough knots for the planner,\n"
          "no more samples than TrajLab stores, and with knots.mode = \"deviation\" a tolerance\n"
          "some n meets, found by planning): exactly the checks of plan and compare, so ok\n"
          "means it plans. Prints ok, or every problem found.\n",
          {},
          runValidate};
}

}  // namespace trajlab::cli
