#pragma once
// Files hold finite numbers only: a result with a NaN or an infinity is refused, never written
// (nlohmann would write it as null, the CSV as "nan"). The writers check every number before the
// first byte, and the message names the method, the column and the time.

#include <cmath>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>

namespace trajlab {

// The refusal: Error "METHOD: COLUMN = nan at t = 0.5 s is not finite; TrajLab writes finite
// numbers only" (without "at t = …" when `t` [s] is not finite itself).
[[noreturn]] void throwNotFinite(double value, std::string_view method, std::string_view column,
                                 double t);

// Throws the refusal when `value` is NaN or infinite.
inline void requireFinite(double value, std::string_view method, std::string_view column,
                          double t) {
  if (!std::isfinite(value)) throwNotFinite(value, method, column, t);
}

// Every number in `value`, the column named by its JSON path below `path` ("joints[0].max_vel").
void requireFiniteJson(const nlohmann::ordered_json& value, std::string_view method,
                       const std::string& path = "");

}  // namespace trajlab
