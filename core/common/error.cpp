#include "common/error.h"

#include <charconv>
#include <cstdio>

namespace trajlab {

namespace {

std::string withDigits(double value, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, value);
  return buf;
}

}  // namespace

std::string fmt(double value) {
  return withDigits(value, 6);
}

std::string fmtBeside(double value, double bound) {
  // Both rounded alike while that tells them apart (rounding keeps their order), else each in
  // its shortest form that reads back exactly (different for different doubles, in their order);
  // that form too where it is the shorter one.
  char buf[40];
  const std::string exact(buf, std::to_chars(buf, buf + sizeof buf, value).ptr);
  for (int digits = 6; digits < 17; ++digits)
    if (std::string text = withDigits(value, digits); text != withDigits(bound, digits))
      return exact.size() < text.size() ? exact : text;
  return exact;
}

std::string countText(double count) {
  return count < 1e15 ? std::to_string(static_cast<long long>(count)) : fmt(count);
}

std::string integerRangeRule(long long lo, long long hi) {
  return "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
}

}  // namespace trajlab
