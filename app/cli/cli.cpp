// trajlab-cli's dispatcher and its core commands (library trajlab_cli_core; cli/all_commands.cpp
// adds the rest).

#include "cli/cli.h"

#include "cli/command.h"
#include "common/error.h"
#include "common/last_resort.h"
#include "scenario/scenario.h"
#include "scenario/scenario_file.h"

namespace trajlab::cli {

namespace {

void overview(const std::vector<Command>& commands, std::ostream& out) {
  out << "usage: trajlab-cli COMMAND [ARGS] [--set key.path=value]...\n\n"
         "TrajLab's command line: the same core as the GUI.\n\ncommands:\n";
  for (const Command& c : commands)
    out << "  " << c.name << std::string(10 - c.name.size(), ' ') << c.summary << "\n";
  out << "\n'trajlab-cli COMMAND --help' explains one command.\n"
         "Exit status: 0 ok, 1 bad input, 2 usage error, 3 stream: a safe stop.\n";
}

}  // namespace

const std::vector<Command>& coreCommands() {
  static const std::vector<Command> list = {knotsCommand(), validateCommand(), importCommand(),
                                            planCommand(),  compareCommand(),  optimizeCommand(),
                                            costCommand(),  streamCommand(),   explainCommand()};
  return list;
}

Scenario scenarioArgument(const Args& args) {
  if (args.positional.empty()) throw UsageError("missing SCENARIO file");
  if (args.positional.size() > 1) throw UsageError("unexpected argument " + args.positional[1]);
  return loadScenario(args.positional[0], args.sets);
}

int runCommands(const std::vector<Command>& commands, const std::vector<std::string>& argv,
                std::ostream& out, std::ostream& err) {
  if (argv.empty()) {
    overview(commands, err);
    return kUsage;
  }
  if (argv[0] == "--help" || argv[0] == "-h" || argv[0] == "help") {
    overview(commands, out);
    return kOk;
  }
  for (const Command& command : commands) {
    if (command.name != argv[0]) continue;
    // Usage errors exit 2, bad input 1, and anything else (a bug, memory exhausted) 1 as well,
    // with a last-resort message.
    return runWithLastResort("trajlab-cli " + command.name, err, [&] {
      try {
        const Args args = parseArgs({argv.begin() + 1, argv.end()}, command.options);
        if (args.help) {
          out << command.usage;
          return int{kOk};
        }
        return command.run(args, out, err);
      } catch (const UsageError& e) {
        err << "trajlab-cli " << command.name << ": " << e.what() << "\n\n" << command.usage;
        return int{kUsage};
      } catch (const Error& e) {
        err << e.what() << "\n";
        return int{kBadInput};
      }
    });
  }
  err << "trajlab-cli: unknown command '" << argv[0] << "'\n\n";
  overview(commands, err);
  return kUsage;
}

}  // namespace trajlab::cli
