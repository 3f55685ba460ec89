#include "link/method_code.h"

#include "link/messages.h"

namespace trajlab {

std::optional<std::uint8_t> methodCode(Method method) {
  if (method == Method::GlobalSpline) return std::nullopt;
  return static_cast<std::uint8_t>(static_cast<int>(method) + 1);
}

std::optional<Method> methodOfCode(std::uint8_t code) {
  if (code < 1 || code > kMaxMethodCode) return std::nullopt;
  return static_cast<Method>(code - 1);
}

}  // namespace trajlab
