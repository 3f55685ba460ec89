#pragma once
// trajlab-cli: every subcommand, callable from tests. Exit codes: 0 ok, 1 bad input, 2 usage.

#include <ostream>
#include <string>
#include <vector>

namespace trajlab::cli {

enum ExitCode { kOk = 0, kBadInput = 1, kUsage = 2 };

// argv without the program name: {"knots", "file.json", "--json"}. Never throws: an exception no
// command expected ends in "trajlab-cli COMMAND: stopped by …" (common/last_resort.h) and 1.
int run(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err);

}  // namespace trajlab::cli
