#include "import/import_text.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include "common/error.h"
#include "common/limits.h"
#include "common/message_text.h"

namespace trajlab {

std::string fileLine(const std::string& file, std::size_t line) {
  return printable(file, 200) + ":" + std::to_string(line);
}

double finiteNumber(std::string_view text, const std::string& where, const std::string& name) {
  double value = 0;
  const char* first = text.data();
  const char* last = first + text.size();
  if (!text.empty() && *first == '+') ++first;  // from_chars takes no plus sign
  const auto [end, error] = std::from_chars(first, last, value);
  if (text.empty() || error != std::errc{} || end != last || !std::isfinite(value))
    throw Error(where + ": " + name + " = " + printable(text, 40) + " must be a finite number");
  return value;
}

Vec2 fileToMetres(const Vec2& p, const Vec2& scale, const Vec2& origin, const std::string& where,
                  const std::string& name) {
  const Vec2 m = origin + scale.cwiseProduct(p);
  if (!(m.cwiseAbs().maxCoeff() <= limits::kMaxCoordinate))
    throw Error(where + ": " + name + " = (" + fmt(p.x()) + ", " + fmt(p.y()) +
                ") in the file is (" + fmt(m.x()) + ", " + fmt(m.y()) + ") m, beyond the ±" +
                fmt(limits::kMaxCoordinate) + " m TrajLab takes");
  return m;
}

}  // namespace trajlab
