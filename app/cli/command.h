#pragma once
// One trajlab-cli subcommand: its name, usage text, options, and what it does.

#include <ostream>
#include <string>
#include <vector>

#include "cli/args.h"
#include "cli/cli.h"
#include "common/error.h"
#include "common/message_text.h"

namespace trajlab {
struct Scenario;
}

namespace trajlab::cli {

struct Command {
  std::string name;
  std::string summary;  // one line for the overview
  std::string usage;    // the full --help text
  OptionSpec options;
  int (*run)(const Args& args, std::ostream& out, std::ostream& err);
};

// The scenario named by the first positional argument, with the --set overrides applied.
// Throws UsageError when no file is given, ScenarioError when it is bad.
Scenario scenarioArgument(const Args& args);

// Runs `step` (planning the scenario of `args`) so that an Error it throws names the scenario
// file in front, as every error found while loading does; a WriteError (the file written while
// planning, a stream's) names its own file and passes as it is.
template <class Step>
auto onScenario(const Args& args, Step&& step) -> decltype(step()) {
  try {
    return step();
  } catch (const WriteError&) {
    throw;
  } catch (const Error& e) {
    throw Error(printable(args.positional.at(0), 200) + ": " + e.what());
  }
}

// The individual commands (each in its own file).
Command knotsCommand();
Command validateCommand();
Command importCommand();
Command planCommand();
Command compareCommand();
Command costCommand();
Command simulateCommand();
Command streamCommand();
Command sweepCommand();
Command optimizeCommand();
Command explainCommand();

}  // namespace trajlab::cli
