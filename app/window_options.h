#pragma once
// The window's command line (`trajlab [FILE] [--screenshot OUT.png] …`), read by trajlab-cli's
// parser and rules (cli/args.h): an unknown option, an option twice (but --set), a missing or
// bad value is a cli::UsageError, which the main reports with windowUsage() and exit status 2.
// Qt's own options (-platform, -style, …) are taken off by QApplication before this reads.

#include <optional>
#include <string>
#include <vector>

namespace trajlab {

struct WindowOptions {
  std::optional<std::string> file;        // the scenario to open (none: the paper's example)
  std::optional<std::string> screenshot;  // render the window to this PNG and exit
  std::string view = "main";              // what --screenshot renders
  std::optional<double> time;             // the time cursor [s] (a finite number)
  std::vector<std::string> sets;          // --set KEY=VALUE, in order
  std::optional<std::string> recovery;    // ask, restore, discard or keep
  bool help = false;                      // --help: print windowUsage() and exit
  bool version = false;                   // --version: print the version and exit
};

// The usage text (--help, and after a usage error).
std::string windowUsage();

// The options in `arguments` (the program name not among them). Throws cli::UsageError "--time
// nan: must be a finite number", "--view top: must be main, 3d, compare, sweep, explain or tour",
// "unknown option --bogus".
WindowOptions parseWindowOptions(const std::vector<std::string>& arguments);

}  // namespace trajlab
