#pragma once
// Command-line arguments of one trajlab-cli subcommand: positionals, options with values, flags,
// the repeatable --set key.path=value and other repeatable options (--limit). Bad usage throws
// UsageError (exit status 2).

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
  std::set<std::string> withValue;     // "--out", "--method", …
  std::set<std::string> flags;         // "--json", "--paper", …
  bool passThrough = false;            // "--" ends the options; what follows is Args::rest
  std::set<std::string> repeatable{};  // of withValue: every use kept, in order (Args::lists)
};

struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;
  std::set<std::string> flags;
  std::vector<std::string> sets;  // --set overrides, in order
  std::vector<std::string> rest;  // after "--" (OptionSpec::passThrough), as given
  // Every value of each repeatable option given, in order (values holds the last).
  std::map<std::string, std::vector<std::string>> lists;
  bool help = false;

  bool has(const std::string& option) const { return values.count(option) || flags.count(option); }
  std::string value(const std::string& option, const std::string& fallback = "") const;
  // The integer value of `option` (`fallback` when it is not given, taken as it is). UsageError
  // "--h x: expected an integer", "--segments 2000000000 is out of range: 1 to 10000".
  int intValue(const std::string& option, int fallback, int lo, int hi) const;
  // The finite number value of `option`, which must be given: UsageError "missing --from", and
  // those of parseReal().
  double realValue(const std::string& option) const;
  // Every value of a repeatable option, in order (none when it is not given).
  std::vector<std::string> all(const std::string& option) const;
};

// `text` as a finite number; `shown` (the option and its text, e.g. "--from x") heads the
// UsageError: "--from x: expected a number", "--from 1e400: the number is beyond the range of a
// double (±1.8e308)", "--from nan: must be a finite number".
double parseReal(const std::string& text, const std::string& shown);

// Parses argv[first…]; "--opt=value" and "--opt value" both work. --set and --help are always
// known. An option given twice is a UsageError ("--out is given twice (a.csv, then b.csv): give
// it once"), except --set and those OptionSpec::repeatable lists.
Args parseArgs(const std::vector<std::string>& argv, const OptionSpec& spec);

}  // namespace trajlab::cli
