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

// A value in a message beside the bound it is checked against: with the fewest significant digits,
// at least fmt's 6, at which the value and the bound read differently, and where 16 do not
// suffice, or where that has fewer significant digits, in its shortest form that reads back
// exactly (as it was typed: "5e-324", not "4.94066e-324"), so that a value never seems to meet the rule it breaks: "servo.timestep =
// 0.010000000000000002 must be at most 0.01". fmtBeside(bound, value) prints the bound alike
// (trailing zeros dropped: "0.01").
std::string fmtBeside(double value, double bound);

// A count exactly ("10000002"), however large ("5.74e+300" beyond 10^15).
std::string countText(double count);

// The rule of an integer setting: "must be an integer from 1 to 100000".
std::string integerRangeRule(long long lo, long long hi);

}  // namespace trajlab
