#include "import/svg_reader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <vector>

#include "common/error.h"
#include "common/file_io.h"
#include "common/limits.h"
#include "common/message_text.h"
#include "import/svg_numbers.h"
#include "import/svg_outline.h"
#include "import/svg_path_data.h"
#include "import/svg_shapes.h"
#include "import/svg_transform.h"
#include "import/xml_scanner.h"

namespace trajlab {
namespace {

// "1st", "2nd", "3rd", "4th", … "11th", "12th", "13th", "21st".
std::string ordinal(int n) {
  const int tens = n % 100, ones = n % 10;
  const char* suffix = tens >= 11 && tens <= 13 ? "th"
                       : ones == 1              ? "st"
                       : ones == 2              ? "nd"
                       : ones == 3              ? "rd"
                                                : "th";
  return std::to_string(n) + suffix;
}

// Elements whose content is never drawn by itself.
bool hidesContent(std::string_view name) {
  static const std::string_view kHiding[] = {
      "defs",  "symbol",         "clipPath",       "mask",   "marker",        "pattern",
      "text",  "linearGradient", "radialGradient", "filter", "foreignObject", "metadata",
      "style", "script",         "title",          "desc"};
  return std::find(std::begin(kHiding), std::end(kHiding), name) != std::end(kHiding);
}

// The document's user units to metres, y up (see svg_reader.h).
Affine documentMap(const XmlEvent& svg, const ImportOptions& options, const std::string& where) {
  const auto attributeError = [&](const char* key, const Error& e) {
    return Error(where + ": " + key + ": " + e.what());
  };
  // width and height in px, when given as lengths (a percentage or "auto" gives none).
  const auto size = [&](const char* key) -> std::optional<double> {
    const std::string* text = svg.attribute(key);
    if (text == nullptr || text->find('%') != std::string::npos || *text == "auto") return {};
    try {
      const double px = svgLengthPx(*text);
      if (!(px > 0)) throw Error("\"" + printable(*text, 40) + "\" must be positive");
      return px;
    } catch (const Error& e) {
      throw attributeError(key, e);
    }
  };
  const std::optional<double> width = size("width"), height = size("height");
  std::optional<Eigen::Vector4d> viewBox;
  if (const std::string* text = svg.attribute("viewBox")) {
    try {
      SvgNumbers in(*text);
      Eigen::Vector4d box;
      for (int i = 0; i < 4; ++i) box[i] = in.number();
      if (!in.atEnd()) throw Error("it holds more than 4 numbers");
      if (!(box[2] > 0 && box[3] > 0))
        throw Error("its width and height must be positive, not " + fmt(box[2]) + " and " +
                    fmt(box[3]));
      viewBox = box;
    } catch (const Error& e) {
      throw attributeError("viewBox", e);
    }
  }
  // Metres per user unit.
  double scale = options.scale > 0 ? options.scale : kMetresPerPx;
  if (options.scale == 0 && viewBox && (width || height)) {
    const double sx = width ? *width * kMetresPerPx / (*viewBox)[2] : INFINITY;
    const double sy = height ? *height * kMetresPerPx / (*viewBox)[3] : INFINITY;
    scale = std::min(sx, sy);
  }
  // The bottom-left corner in user units.
  const double left = viewBox ? (*viewBox)[0] : 0;
  const double bottom = viewBox ? (*viewBox)[1] + (*viewBox)[3] : height ? *height : 0;
  Affine map;
  map.linear << scale, 0, 0, -scale;
  map.offset = options.origin + scale * Vec2(-left, bottom);
  return map;
}

// What the reader keeps of each open element.
struct Open {
  Affine toMetres;
  bool hidden = false;
};

}  // namespace

Drawing readSvg(const std::string& path, const ImportOptions& options) {
  const std::string file = printable(path, 200);
  if (!(options.flattenTolerance > 0 && std::isfinite(options.flattenTolerance)))
    throw Error(file + ": the flattening tolerance " + fmt(options.flattenTolerance) +
                " m must be a positive number");
  if (!(options.scale >= 0 && std::isfinite(options.scale)))
    throw Error(file + ": the scale " + fmt(options.scale) + " m per unit must be 0 or positive");
  const std::string text = readFile(path);
  XmlScanner xml(text, limits::kMaxSvgDepth);
  PieceBudget budget(file);
  const SvgOutlineContext context{file, options.flattenTolerance, &budget};
  Drawing drawing;
  std::vector<Open> open;
  std::map<std::string, int> seen;  // elements of each name so far, for "the 3rd <path>"
  XmlEvent e;
  try {
    while (xml.next(e)) {
      if (e.kind == XmlEvent::Kind::End) {
        open.pop_back();
        continue;
      }
      // Namespaced SVG ("svg:path") is SVG; other namespaces' elements are not drawn.
      std::string name = e.name.starts_with("svg:") ? e.name.substr(4) : e.name;
      const int nth = ++seen[name];
      const std::string* id = e.attribute("id");
      const std::string where = (id != nullptr ? "<" + name + " id=\"" + printable(*id, 40) + "\">"
                                               : "the " + ordinal(nth) + " <" + name + ">") +
                                " (line " + std::to_string(e.line) + ")";
      if (open.empty() && name != "svg")
        throw Error(file + ": " + where + ": the root element must be <svg>");
      Open here;
      here.hidden = name.find(':') != std::string::npos || hidesContent(name) ||
                    (!open.empty() && open.back().hidden);
      const auto attributeError = [&](const std::string& key, const Error& error) {
        return Error(file + ": " + where + ": " + key + ": " + error.what());
      };
      Affine own;
      if (const std::string* transform = e.attribute("transform")) {
        try {
          own = parseTransform(*transform);
        } catch (const Error& error) {
          throw attributeError("transform", error);
        }
      }
      here.toMetres = open.empty() ? documentMap(e, options, file + ": " + where).after(own)
                                   : open.back().toMetres.after(own);
      open.push_back(here);
      if (here.hidden || (name != "path" && !isSvgShape(name))) continue;
      const std::size_t most = limits::kMaxPathPoints;
      std::vector<PathCommand> commands;
      try {
        if (name == "path") {
          if (const std::string* d = e.attribute("d")) commands = parsePathData(*d, most);
        } else {
          commands = shapeCommands(e, most);
        }
      } catch (const Error& error) {
        throw Error(file + ": " + where + ": " + (name == "path" ? "d: " : "") + error.what());
      }
      appendOutline(commands, here.toMetres, where, context, drawing.paths);
    }
  } catch (const Error& error) {
    // The scanner's "line N: …" gets the file's name; the rest have it.
    const std::string message = error.what();
    if (message.starts_with("line ")) throw Error(file + ": " + message);
    throw;
  }
  if (seen.count("svg") == 0) throw Error(file + ": it holds no <svg> element");
  if (drawing.paths.empty())
    throw Error(file +
                ": it draws nothing TrajLab follows (a <path>, <line>, <polyline>, "
                "<polygon>, <rect>, <circle> or <ellipse> outside <defs>)");
  return drawing;
}

}  // namespace trajlab
