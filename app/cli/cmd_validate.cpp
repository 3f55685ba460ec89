// trajlab-cli validate: ok, or every problem found in a scenario.

#include "cli/command.h"
#include "scenario/scenario_file.h"

namespace trajlab::cli {

namespace {

int runValidate(const Args& args, std::ostream& out, std::ostream& err) {
  try {
    const Scenario scenario = scenarioArgument(args);
    out << args.positional[0] << ": ok (" << scenario.name << ")\n";
    return kOk;
  } catch (const ScenarioError& e) {
    for (const auto& problem : e.problems()) err << problem << "\n";
    err << e.problems().size() << " problem" << (e.problems().size() == 1 ? "" : "s") << " found\n";
    return kBadInput;
  }
}

}  // namespace

Command validateCommand() {
  return {"validate",
          "check a scenario file: ok, or every problem found",
          "usage: trajlab-cli validate SCENARIO [--set key.path=value]...\n\n"
          "Reads SCENARIO and checks its form (types, unknown keys) and meaning (ranges,\n"
          "reachable knots, enough knots for the planner). Prints ok, or every problem found.\n",
          {},
          runValidate};
}

}  // namespace trajlab::cli
