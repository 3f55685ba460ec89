#pragma once
// SVG's basic shapes as path commands (in user units): <line>, <polyline>, <polygon>, <rect>
// (rounded corners as quarter arcs), <circle> and <ellipse> (each as two half arcs); and SVG
// lengths with their units.

#include <cstddef>
#include <string_view>
#include <vector>

#include "import/svg_path_data.h"
#include "import/xml_scanner.h"

namespace trajlab {

// Whether `name` is one of the basic shapes.
bool isSvgShape(std::string_view name);

// The outline of the shape `element` (empty when SVG does not render it: a zero width, height or
// radius), at most `maxCommands` commands. Throws Error "ATTRIBUTE: what is wrong", e.g.
// "r: \"-1\" must not be negative", "points: it holds an odd count of numbers (3)".
std::vector<PathCommand> shapeCommands(const XmlEvent& element, std::size_t maxCommands);

// A length in px (user units): a number and a unit (px, mm, cm, in, pt, pc, or none = px).
// Throws Error "\"5em\": em is not a unit TrajLab reads (px, mm, cm, in, pt, pc)" or a number's.
double svgLengthPx(std::string_view text);

// Metres per px (1/96 in).
constexpr double kMetresPerPx = 0.0254 / 96;

}  // namespace trajlab
