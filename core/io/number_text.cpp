#include "io/number_text.h"

#include <charconv>

namespace trajlab {

std::string exactNumber(double value) {
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, result.ptr);
}

}  // namespace trajlab
