#include "import/dxf_groups.h"

#include <charconv>
#include <cmath>

#include "common/error.h"
#include "common/limits.h"
#include "common/message_text.h"

namespace trajlab {
namespace {

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

bool parseInteger(std::string_view s, long long& value) {
  s = trimmed(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
  return !s.empty() && error == std::errc() && end == s.data() + s.size();
}

bool parseFinite(std::string_view s) {
  s = trimmed(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double value = 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
  return !s.empty() && error == std::errc() && end == s.data() + s.size() && std::isfinite(value);
}

bool isDrawn(std::string_view kind) {
  return kind == "LINE" || kind == "ARC" || kind == "CIRCLE" || kind == "LWPOLYLINE" ||
         kind == "POLYLINE" || kind == "VERTEX";
}

// The group codes of a vertex or point count dxflib allocates arrays for, per entity kind.
bool isCount(std::string_view kind, long long code) {
  return (kind == "LWPOLYLINE" && code == 90) || (kind == "SPLINE" && code >= 72 && code <= 74) ||
         (kind == "LEADER" && code == 76);
}

}  // namespace

std::string DxfEntityMark::name() const {
  return kind + " (" + (handle.empty() ? "entity " + std::to_string(index) : "handle " + handle) +
         ", line " + std::to_string(line) + ")";
}

std::vector<DxfEntityMark> checkDxfGroups(std::string_view text, const std::string& file) {
  const auto fail = [&](int line, const std::string& why) {
    return Error(file + ": line " + std::to_string(line) + ": " + why);
  };
  std::vector<DxfEntityMark> marks;
  std::string section, kind;  // where we are: the section, the entity (its 0 group's value)
  int kindLine = 0, entities = 0;
  bool inEntities = false;
  DxfEntityMark* mark = nullptr;             // the drawn entity being read, if any
  long long vertices = -1, vertexCount = 0;  // LWPOLYLINE: its group 90; its 10 groups
  const auto endEntity = [&] {
    if (kind == "LWPOLYLINE" && vertices >= 0 && vertexCount != vertices)
      throw fail(kindLine, "LWPOLYLINE has " + std::to_string(vertexCount) +
                               " vertices (group 10), not the " + std::to_string(vertices) +
                               " its group 90 says");
  };
  std::size_t pos = 0;
  int line = 0;
  long long code = -1;
  std::string_view lastValue;
  bool wantCode = true;
  int codeLine = 0;
  while (pos < text.size()) {
    const std::size_t newline = text.find('\n', pos);
    const std::size_t end = newline == std::string_view::npos ? text.size() : newline;
    const std::string_view raw = text.substr(pos, end - pos);
    pos = newline == std::string_view::npos ? text.size() : newline + 1;
    ++line;
    if (raw.find('\0') != std::string_view::npos || raw.starts_with("AutoCAD Binary DXF"))
      throw fail(line,
                 "it holds a NUL byte or the binary DXF sentinel: a binary DXF, which "
                 "TrajLab does not read (save the drawing as ASCII DXF)");
    if (raw.size() + 1 > kDxfMaxLineLength)
      throw fail(line, "it has " + std::to_string(raw.size()) + " characters, more than the " +
                           std::to_string(kDxfMaxLineLength - 1) + " dxflib reads in a line");
    if (wantCode) {
      if (!parseInteger(raw, code) || code < 0 || code > 1071)
        throw fail(line, "the group code \"" + printable(trimmed(raw), 20) +
                             "\" must be an integer from 0 to 1071");
      codeLine = line;
      wantCode = false;
      continue;
    }
    wantCode = true;
    const std::string_view value = trimmed(raw);
    lastValue = value;
    if (code == 0) {
      // A new entity (or section mark): the one before is complete.
      endEntity();
      kind = std::string(value);
      kindLine = line;
      mark = nullptr;
      vertices = -1;
      vertexCount = 0;
      if (kind == "ENDSEC") inEntities = false;
      if (inEntities && kind != "ENDSEC") {
        if (++entities > limits::kMaxPathPoints)
          throw fail(line, "the ENTITIES section holds more than " +
                               std::to_string(limits::kMaxPathPoints) +
                               " entities; TrajLab reads at most " +
                               std::to_string(limits::kMaxPathPoints));
        if (isDrawn(kind) && kind != "VERTEX") {
          marks.push_back({kind, line, "", entities});
          mark = &marks.back();
        }
      }
      continue;
    }
    if (kind == "SECTION" && code == 2) {
      section = std::string(value);
      inEntities = section == "ENTITIES";
      continue;
    }
    if (mark != nullptr && code == 5) mark->handle = printable(value, 20);
    // Counts dxflib allocates for.
    if (isCount(kind, code)) {
      long long count = 0;
      if (!parseInteger(value, count) || count < 0 || count > limits::kMaxPathPoints)
        throw fail(line, kind + " group " + std::to_string(code) + " = \"" + printable(value, 20) +
                             "\" must be an integer from 0 to " +
                             std::to_string(limits::kMaxPathPoints));
      if (kind == "LWPOLYLINE") vertices = count;
    }
    if (kind == "LWPOLYLINE" && code == 10) {
      if (vertices < 0) throw fail(line, "LWPOLYLINE gives a vertex before its count (group 90)");
      ++vertexCount;
    }
    // The numbers of what TrajLab draws (dxflib would read anything else as 0).
    if (inEntities && isDrawn(kind)) {
      const bool real = (code >= 10 && code <= 59) || (code >= 210 && code <= 239);
      const bool integer = code >= 60 && code <= 99;
      long long ignored = 0;
      if ((real && !parseFinite(value)) || (integer && !parseInteger(value, ignored)))
        throw fail(line, kind + " group " + std::to_string(code) + " = \"" + printable(value, 20) +
                             "\" must be " + (real ? "a finite number" : "an integer"));
    }
  }
  if (!wantCode)
    throw fail(codeLine,
               "the group code " + std::to_string(code) + " has no value (a truncated file?)");
  if (!(code == 0 && lastValue == "EOF"))
    throw Error(file + ": it ends at line " + std::to_string(line) +
                " without the 0/EOF group that ends a DXF (a truncated file?)");
  return marks;
}

}  // namespace trajlab
