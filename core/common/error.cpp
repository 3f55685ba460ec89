#include "common/error.h"

#include <cstdio>

namespace trajlab {

std::string fmt(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  return buf;
}

}  // namespace trajlab
