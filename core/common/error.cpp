#include "common/error.h"

#include <charconv>
#include <cstdio>
#include <string>

namespace trajlab {

namespace {

std::string withDigits(double value, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, value);
  return buf;
}

// The significant digits of a number's text: those of its mantissa without leading and trailing
// zeros ("100000" and "1e+05": 1; "4.94066e-324": 6).
std::size_t significantDigits(const std::string& text) {
  std::string digits;
  for (const char c : text.substr(0, text.find_first_of("eE")))
    if (c >= '0' && c <= '9') digits += c;
  const std::size_t first = digits.find_first_not_of('0');
  return first == std::string::npos ? 0 : digits.find_last_not_of('0') - first + 1;
}

}  // namespace

std::string fmt(double value) {
  return withDigits(value, 6);
}

std::string fmtBeside(double value, double bound) {
  // Both rounded alike while that tells them apart (rounding keeps their order), else each in
  // its shortest form that reads back exactly (different for different doubles, in their order);
  // that form too where it has fewer digits.
  char buf[40];
  const std::string exact(buf, std::to_chars(buf, buf + sizeof buf, value).ptr);
  for (int digits = 6; digits < 17; ++digits)
    if (std::string text = withDigits(value, digits); text != withDigits(bound, digits))
      return significantDigits(exact) < significantDigits(text) ? exact : text;
  return exact;
}

std::string countText(double count) {
  return count < 1e15 ? std::to_string(static_cast<long long>(count)) : fmt(count);
}

std::string integerRangeRule(long long lo, long long hi) {
  return "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
}

}  // namespace trajlab
