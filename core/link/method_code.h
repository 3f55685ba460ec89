#pragma once
// The method codes of CONFIG (spec "CONFIG"): each method's descriptor's wire code (plan/method.h),
// 1 … 14 today, for every method but global-spline, which is off-line by definition and cannot run
// on a controller.

#include <cstdint>
#include <optional>

#include "plan/method_id.h"

namespace trajlab {

// The code of `method`, or nothing for a method a controller cannot run (global-spline).
std::optional<std::uint8_t> methodCode(Method method);

// The method of `code`, or nothing for a code no method has.
std::optional<Method> methodOfCode(std::uint8_t code);

// The largest code a method has (14 today; CONFIG refuses any code no method has).
std::uint8_t maxMethodCode();

}  // namespace trajlab
