#pragma once
// Command-line arguments of one trajlab-cli subcommand: positionals, options with values, flags,
// and the repeatable --set key.path=value. Bad usage throws UsageError (exit status 2).

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace trajlab::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct OptionSpec {
  std::set<std::string> withValue;  // "--out", "--method", …
  std::set<std::string> flags;      // "--json", "--paper", …
  bool passThrough = false;         // "--" ends the options; what follows is Args::rest
};

struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;
  std::set<std::string> flags;
  std::vector<std::string> sets;  // --set overrides, in order
  std::vector<std::string> rest;  // after "--" (OptionSpec::passThrough), as given
  bool help = false;

  bool has(const std::string& option) const { return values.count(option) || flags.count(option); }
  std::string value(const std::string& option, const std::string& fallback = "") const;
  // The integer value of `option` (`fallback` when it is not given, taken as it is). UsageError
  // "--h x: expected an integer", "--segments 2000000000 is out of range: 1 to 10000".
  int intValue(const std::string& option, int fallback, int lo, int hi) const;
};

// Parses argv[first…]; "--opt=value" and "--opt value" both work. --set and --help are always
// known.
Args parseArgs(const std::vector<std::string>& argv, const OptionSpec& spec);

}  // namespace trajlab::cli
