#include "cli/args.h"

namespace trajlab::cli {

std::string Args::value(const std::string& option, const std::string& fallback) const {
  const auto it = values.find(option);
  return it == values.end() ? fallback : it->second;
}

int Args::intValue(const std::string& option, int fallback) const {
  const auto it = values.find(option);
  if (it == values.end()) return fallback;
  size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(it->second, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != it->second.size())
    throw UsageError(option + " " + it->second + ": expected an integer");
  return v;
}

Args parseArgs(const std::vector<std::string>& argv, const OptionSpec& spec) {
  Args args;
  for (size_t i = 0; i < argv.size(); ++i) {
    std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      args.help = true;
      continue;
    }
    if (arg.rfind("--", 0) != 0 || arg == "--") {
      args.positional.push_back(arg);
      continue;
    }
    // Split "--opt=value".
    std::string value;
    bool inlineValue = false;
    if (const size_t eq = arg.find('='); eq != std::string::npos) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      inlineValue = true;
    }
    const bool takesValue = arg == "--set" || spec.withValue.count(arg);
    if (!takesValue && !spec.flags.count(arg)) throw UsageError("unknown option " + arg);
    if (!takesValue) {
      if (inlineValue) throw UsageError(arg + " takes no value");
      args.flags.insert(arg);
      continue;
    }
    if (!inlineValue) {
      if (i + 1 >= argv.size()) throw UsageError(arg + " needs a value");
      value = argv[++i];
    }
    if (arg == "--set")
      args.sets.push_back(value);
    else
      args.values[arg] = value;
  }
  return args;
}

}  // namespace trajlab::cli
