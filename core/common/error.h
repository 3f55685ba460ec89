#pragma once
// The one error type of TrajLab's core: every bad input ends here, with a message that names the
// thing, the value and the rule it breaks. Tests check these messages exactly.

#include <stdexcept>
#include <string>

namespace trajlab {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// An Error of writing a file ("cannot write FILE: reason"): it names the file written, so a command
// reports it as it is, never as a fault of the input it was working on.
class WriteError : public Error {
 public:
  using Error::Error;
};

// Formats a double with up to 6 significant digits for messages ("0.5", "1e-07").
std::string fmt(double value);

// A count exactly ("10000002"), however large ("5.74e+300" beyond 10^15).
std::string countText(double count);

// The rule of an integer setting: "must be an integer from 1 to 100000".
std::string integerRangeRule(long long lo, long long hi);

}  // namespace trajlab
