#pragma once
// trajlab-cli: every subcommand, callable from tests. Exit codes: 0 ok, 1 bad input, 2 usage.
// run() (library trajlab_cli) has every command; runCommands() (trajlab_cli_core) runs a given
// list, such as coreCommands(): the ones that need neither widgets nor MuJoCo. A Command
// (cli/command.h) is a name, its texts, its options and what it runs.

#include <ostream>
#include <string>
#include <vector>

namespace trajlab::cli {

struct Command;

enum ExitCode { kOk = 0, kBadInput = 1, kUsage = 2 };

// argv without the program name: {"knots", "file.json", "--json"}. Never throws: an exception no
// command expected ends in "trajlab-cli COMMAND: stopped by …" (common/last_resort.h) and 1.
int run(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err);

// The subcommands, in the order --help lists them (library trajlab_cli).
const std::vector<Command>& commands();
// Those that need only trajlab_core and trajlab_transport, in the same order (trajlab_cli_core):
// all but sweep (its --plot draws with the widgets) and simulate (MuJoCo).
const std::vector<Command>& coreCommands();

// run() over `commands` only: the overview lists them, any other name is unknown.
int runCommands(const std::vector<Command>& commands, const std::vector<std::string>& argv,
                std::ostream& out, std::ostream& err);

}  // namespace trajlab::cli
