#include "cli/args.h"

#include <charconv>
#include <cmath>

#include "common/message_text.h"

namespace trajlab::cli {

std::string Args::value(const std::string& option, const std::string& fallback) const {
  const auto it = values.find(option);
  return it == values.end() ? fallback : it->second;
}

int Args::intValue(const std::string& option, int fallback, int lo, int hi) const {
  const auto it = values.find(option);
  if (it == values.end()) return fallback;
  // An optional sign and digits only, then the value however long (as written in messages).
  const std::string_view text = it->second;
  const std::string_view digits = text.substr(!text.empty() && text[0] == '+' ? 1 : 0);
  const size_t first = !digits.empty() && digits[0] == '-' ? 1 : 0;
  if (digits.size() == first || digits.find_first_not_of("0123456789", first) != digits.npos)
    throw UsageError(option + " " + printable(text) + ": expected an integer");
  long long v = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (error == std::errc::result_out_of_range || v < lo || v > hi)
    throw UsageError(option + " " + printable(text) + " is out of range: " + std::to_string(lo) +
                     " to " + std::to_string(hi));
  return static_cast<int>(v);
}

double Args::realValue(const std::string& option) const {
  const auto it = values.find(option);
  if (it == values.end()) throw UsageError("missing " + option);
  return parseReal(it->second, option + " " + printable(it->second));
}

std::vector<std::string> Args::all(const std::string& option) const {
  const auto it = lists.find(option);
  return it == lists.end() ? std::vector<std::string>{} : it->second;
}

double parseReal(const std::string& text, const std::string& shown) {
  // from_chars (locale-independent): the whole text, an optional '+' in front. Beyond double
  // range is refused; below it (an exponent too negative) reads as zero, as JSON numbers do.
  const std::string_view digits =
      std::string_view(text).substr(text.size() > 1 && text[0] == '+' && text[1] != '-' ? 1 : 0);
  double v = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (end != digits.data() + digits.size() ||
      (error != std::errc() && error != std::errc::result_out_of_range))
    throw UsageError(shown + ": expected a number");
  if (error == std::errc::result_out_of_range) {
    const size_t e = digits.find_first_of("eE");
    if (e == digits.npos || e + 1 >= digits.size() || digits[e + 1] != '-')
      throw UsageError(shown + ": the number is beyond the range of a double (±1.8e308)");
    v = digits[0] == '-' ? -0.0 : 0.0;
  }
  if (!std::isfinite(v)) throw UsageError(shown + ": must be a finite number");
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
    if (arg == "--" && spec.passThrough) {
      args.rest.assign(argv.begin() + static_cast<long>(i) + 1, argv.end());
      break;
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
    if (!takesValue && !spec.flags.count(arg)) throw UsageError("unknown option " + printable(arg));
    if (!takesValue) {
      if (inlineValue) throw UsageError(arg + " takes no value");
      if (!args.flags.insert(arg).second) throw UsageError(arg + " is given twice: give it once");
      continue;
    }
    if (!inlineValue) {
      if (i + 1 >= argv.size()) throw UsageError(arg + " needs a value");
      value = argv[++i];
    }
    // Only --set and the repeatable options may come more than once: of any other, which one
    // was meant is not for TrajLab to guess.
    if (const auto given = args.values.find(arg);
        given != args.values.end() && !spec.repeatable.count(arg))
      throw UsageError(arg + " is given twice (" + printable(given->second) + ", then " +
                       printable(value) + "): give it once");
    if (arg == "--set")
      args.sets.push_back(value);
    else
      args.values[arg] = value;
    if (spec.repeatable.count(arg)) args.lists[arg].push_back(value);
  }
  return args;
}

}  // namespace trajlab::cli
