#include "link/method_code.h"
#include "plan/method_info.h"

#include <algorithm>

namespace trajlab {

std::optional<std::uint8_t> methodCode(Method method) {
  const int code = methodInfo(method).wireCode;
  if (code == 0) return std::nullopt;
  return static_cast<std::uint8_t>(code);
}

std::optional<Method> methodOfCode(std::uint8_t code) {
  if (code == 0) return std::nullopt;
  for (const MethodInfo& info : allMethods())
    if (info.wireCode == code) return info.method;
  return std::nullopt;
}

std::uint8_t maxMethodCode() {
  int code = 0;
  for (const MethodInfo& info : allMethods()) code = std::max(code, info.wireCode);
  return static_cast<std::uint8_t>(code);
}

}  // namespace trajlab
