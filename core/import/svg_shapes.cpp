#include "import/svg_shapes.h"

#include <algorithm>
#include <string>

#include "common/error.h"
#include "common/message_text.h"
#include "import/svg_numbers.h"

namespace trajlab {
namespace {

using Kind = PathCommand::Kind;

PathCommand moveTo(const Vec2& p) {
  return {Kind::Move, p};
}
PathCommand lineTo(const Vec2& p) {
  return {Kind::Line, p};
}
PathCommand close(const Vec2& start) {
  return {Kind::Close, start};
}
PathCommand arcTo(const Vec2& p, double rx, double ry) {
  PathCommand c{Kind::Arc, p};
  c.rx = rx;
  c.ry = ry;
  c.sweep = true;  // towards +y in user units (clockwise on the screen, as SVG draws shapes)
  return c;
}

// An attribute's length [px] (`fallback` when absent), with its name in any error.
double lengthAttribute(const XmlEvent& element, std::string_view key, double fallback,
                       bool nonNegative) {
  const std::string* text = element.attribute(key);
  if (text == nullptr) return fallback;
  try {
    const double value = svgLengthPx(*text);
    if (nonNegative && value < 0)
      throw Error("\"" + printable(*text, 40) + "\" must not be negative");
    return value;
  } catch (const Error& e) {
    throw Error(std::string(key) + ": " + e.what());
  }
}

// An ellipse (a circle when rx = ry) from its rightmost point, as two half arcs.
std::vector<PathCommand> ellipse(const Vec2& c, double rx, double ry) {
  const Vec2 right = c + Vec2(rx, 0);
  return {moveTo(right), arcTo(c - Vec2(rx, 0), rx, ry), arcTo(right, rx, ry), close(right)};
}

std::vector<PathCommand> rect(const XmlEvent& e) {
  const double x = lengthAttribute(e, "x", 0, false), y = lengthAttribute(e, "y", 0, false);
  const double w = lengthAttribute(e, "width", 0, true), h = lengthAttribute(e, "height", 0, true);
  // Corner radii: one given stands for both; each at most half the side (SVG 2, 10.2).
  const bool hasRx = e.attribute("rx") != nullptr, hasRy = e.attribute("ry") != nullptr;
  double rx = lengthAttribute(e, "rx", 0, true), ry = lengthAttribute(e, "ry", 0, true);
  if (hasRx && !hasRy) ry = rx;
  if (hasRy && !hasRx) rx = ry;
  rx = std::min(rx, w / 2);
  ry = std::min(ry, h / 2);
  if (w == 0 || h == 0) return {};
  if (rx == 0 || ry == 0) {
    return {moveTo({x, y}), lineTo({x + w, y}), lineTo({x + w, y + h}), lineTo({x, y + h}),
            close({x, y})};
  }
  const Vec2 start(x + rx, y);
  return {moveTo(start),
          lineTo({x + w - rx, y}),
          arcTo({x + w, y + ry}, rx, ry),
          lineTo({x + w, y + h - ry}),
          arcTo({x + w - rx, y + h}, rx, ry),
          lineTo({x + rx, y + h}),
          arcTo({x, y + h - ry}, rx, ry),
          lineTo({x, y + ry}),
          arcTo(start, rx, ry),
          close(start)};
}

std::vector<PathCommand> polyline(const XmlEvent& e, bool closed, std::size_t maxCommands) {
  std::vector<PathCommand> commands;
  const std::string* text = e.attribute("points");
  if (text == nullptr) return commands;
  try {
    SvgNumbers in(*text);
    std::size_t numbers = 0;
    while (!in.atEnd()) {
      const double x = in.number();
      ++numbers;
      if (in.atEnd())
        throw Error("it holds an odd count of numbers (" + std::to_string(numbers) + ")");
      const Vec2 p(x, in.number());
      ++numbers;
      if (commands.size() >= maxCommands)
        throw Error("it holds more than " + std::to_string(maxCommands) + " points");
      commands.push_back(commands.empty() ? moveTo(p) : lineTo(p));
    }
  } catch (const Error& error) {
    throw Error(std::string("points: ") + error.what());
  }
  if (closed && !commands.empty()) commands.push_back(close(commands.front().end));
  return commands;
}

}  // namespace

bool isSvgShape(std::string_view name) {
  return name == "line" || name == "polyline" || name == "polygon" || name == "rect" ||
         name == "circle" || name == "ellipse";
}

double svgLengthPx(std::string_view text) {
  SvgNumbers in(text);
  const double value = in.number();
  std::string_view unit = text.substr(std::min(text.size(), in.position() - 1));
  while (!unit.empty() &&
         (unit.back() == ' ' || unit.back() == '\t' || unit.back() == '\n' || unit.back() == '\r'))
    unit.remove_suffix(1);
  static const std::pair<std::string_view, double> kUnits[] = {
      {"", 1},           {"px", 1},         {"in", 96},      {"mm", 96 / 25.4},
      {"cm", 96 / 2.54}, {"pt", 96.0 / 72}, {"pc", 96.0 / 6}};
  for (const auto& [name, px] : kUnits)
    if (unit == name) return value * px;
  throw Error("\"" + printable(text, 40) + "\": " + printable(unit, 20) +
              " is not a unit TrajLab reads (px, mm, cm, in, pt, pc, or none)");
}

std::vector<PathCommand> shapeCommands(const XmlEvent& e, std::size_t maxCommands) {
  if (e.name == "line") {
    const Vec2 from(lengthAttribute(e, "x1", 0, false), lengthAttribute(e, "y1", 0, false));
    const Vec2 to(lengthAttribute(e, "x2", 0, false), lengthAttribute(e, "y2", 0, false));
    return {moveTo(from), lineTo(to)};
  }
  if (e.name == "polyline" || e.name == "polygon")
    return polyline(e, e.name == "polygon", maxCommands);
  if (e.name == "rect") return rect(e);
  const Vec2 c(lengthAttribute(e, "cx", 0, false), lengthAttribute(e, "cy", 0, false));
  if (e.name == "circle") {
    const double r = lengthAttribute(e, "r", 0, true);
    return r == 0 ? std::vector<PathCommand>{} : ellipse(c, r, r);
  }
  const double rx = lengthAttribute(e, "rx", 0, true), ry = lengthAttribute(e, "ry", 0, true);
  return rx == 0 || ry == 0 ? std::vector<PathCommand>{} : ellipse(c, rx, ry);
}

}  // namespace trajlab
