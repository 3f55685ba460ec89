#include "import/svg_transform.h"

#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/message_text.h"
#include "common/vec2.h"
#include "import/svg_numbers.h"

namespace trajlab {
namespace {

// The map of one transform function of its numbers; throws when it takes another count.
Affine transformOf(const std::string& name, const std::vector<double>& v) {
  const auto need = [&](std::size_t a, std::size_t b, const std::string& counts) {
    if (v.size() != a && v.size() != b)
      throw Error(name + " takes " + counts + " numbers, not " + std::to_string(v.size()));
  };
  Affine m;
  if (name == "matrix") {
    need(6, 6, "6");
    m.linear << v[0], v[2], v[1], v[3];
    m.offset = Vec2(v[4], v[5]);
  } else if (name == "translate") {
    need(1, 2, "1 or 2");
    m.offset = Vec2(v[0], v.size() == 2 ? v[1] : 0);
  } else if (name == "scale") {
    need(1, 2, "1 or 2");
    m.linear = Vec2(v[0], v.size() == 2 ? v[1] : v[0]).asDiagonal();
  } else if (name == "rotate") {
    need(1, 3, "1 or 3");
    const double a = degToRad(v[0]);
    m.linear << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    if (v.size() == 3) {  // about (cx, cy): translate(c) rotate(a) translate(−c)
      const Vec2 c(v[1], v[2]);
      m.offset = c - m.linear * c;
    }
  } else if (name == "skewX") {
    need(1, 1, "1");
    m.linear(0, 1) = std::tan(degToRad(v[0]));
  } else if (name == "skewY") {
    need(1, 1, "1");
    m.linear(1, 0) = std::tan(degToRad(v[0]));
  }
  return m;
}

}  // namespace

Affine parseTransform(std::string_view text) {
  Affine total;
  SvgNumbers in(text);
  while (!in.atEnd()) {
    // A name, "(", numbers, ")".
    const std::size_t at = in.position();
    std::string name;
    while (std::isalpha(static_cast<unsigned char>(in.peek())) && name.size() < 20)
      name += in.take();
    if (name != "matrix" && name != "translate" && name != "scale" && name != "rotate" &&
        name != "skewX" && name != "skewY")
      throw Error("unknown transform \"" + printable(name.empty() ? in.rest() : name, 20) +
                  "\" at character " + std::to_string(at));
    if (in.peek() != '(')
      throw Error("\"(\" must follow " + name + " at character " + std::to_string(in.position()));
    in.take();
    std::vector<double> values;
    while (in.numberNext() && values.size() < 7) values.push_back(in.number());
    if (in.peek() != ')')
      throw Error(in.atEnd() ? name + " has no \")\""
                             : "\")\" must end " + name + " at character " +
                                   std::to_string(in.position()));
    in.take();
    total = total.after(transformOf(name, values));
  }
  return total;
}

}  // namespace trajlab
