#include "io/finite_values.h"

#include <nlohmann/json.hpp>

#include "common/error.h"

namespace trajlab {

void throwNotFinite(double value, std::string_view method, std::string_view column, double t) {
  const std::string at = std::isfinite(t) ? " at t = " + fmt(t) + " s" : "";
  throw Error(std::string(method) + ": " + std::string(column) + " = " + fmt(value) + at +
              " is not finite; TrajLab writes finite numbers only");
}

void requireFiniteJson(const nlohmann::ordered_json& value, std::string_view method,
                       const std::string& path) {
  if (value.is_number_float()) {
    requireFinite(value.get<double>(), method, path, NAN);
  } else if (value.is_object()) {
    for (const auto& [key, item] : value.items())
      requireFiniteJson(item, method, path.empty() ? key : path + "." + key);
  } else if (value.is_array()) {
    for (size_t i = 0; i < value.size(); ++i)
      requireFiniteJson(value[i], method, path + "[" + std::to_string(i) + "]");
  }
}

}  // namespace trajlab
