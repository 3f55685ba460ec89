#pragma once
// trajlab-cli run in-process for tests: its exit status and what it printed. runCli has every
// command (links trajlab_cli); runCoreCli the core ones only (trajlab_cli_core: no widgets, no
// MuJoCo), for the core-side test programs.

#include <sstream>
#include <string>
#include <vector>

#include "cli/cli.h"
#include "common/resource_dir.h"

namespace trajlab {

struct CliResult {
  int code;         // exit status
  std::string out;  // standard output
  std::string err;  // standard error
};

inline CliResult runCli(const std::vector<std::string>& argv) {
  std::ostringstream out, err;
  const int code = cli::run(argv, out, err);
  return {code, out.str(), err.str()};
}

inline CliResult runCoreCli(const std::vector<std::string>& argv) {
  std::ostringstream out, err;
  const int code = cli::runCommands(cli::coreCommands(), argv, out, err);
  return {code, out.str(), err.str()};
}

// The paper's example, the scenario most tests start from.
inline const std::string kPaper = paperExampleFile();

}  // namespace trajlab
