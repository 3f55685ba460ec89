// trajlab-cli's full command list: the core commands with sweep and simulate, which need the
// widgets (sweep --plot) and MuJoCo (simulate); library trajlab_cli.

#include "cli/cli.h"
#include "cli/command.h"

namespace trajlab::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> list = {knotsCommand(),    validateCommand(), importCommand(),
                                            planCommand(),     compareCommand(),  sweepCommand(),
                                            optimizeCommand(), simulateCommand(), costCommand(),
                                            streamCommand(),   explainCommand()};
  return list;
}

int run(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err) {
  return runCommands(commands(), argv, out, err);
}

}  // namespace trajlab::cli
