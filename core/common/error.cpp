#include "common/error.h"

#include <cstdio>

namespace trajlab {

std::string fmt(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  return buf;
}

std::string countText(double count) {
  return count < 1e15 ? std::to_string(static_cast<long long>(count)) : fmt(count);
}

std::string integerRangeRule(long long lo, long long hi) {
  return "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
}

}  // namespace trajlab
