#include "import/csv_points_reader.h"

#include <cctype>
#include <string_view>
#include <vector>

#include "common/error.h"
#include "common/file_io.h"
#include "common/message_text.h"
#include "import/import_text.h"
#include "import/piece_budget.h"

namespace trajlab {

namespace {

// The fields of a row, spaces around each dropped.
std::vector<std::string_view> fields(std::string_view row) {
  std::vector<std::string_view> out;
  while (true) {
    const std::size_t comma = row.find(',');
    std::string_view field = row.substr(0, comma);
    while (!field.empty() && std::isspace(static_cast<unsigned char>(field.front())))
      field.remove_prefix(1);
    while (!field.empty() && std::isspace(static_cast<unsigned char>(field.back())))
      field.remove_suffix(1);
    out.push_back(field);
    if (comma == std::string_view::npos) return out;
    row.remove_prefix(comma + 1);
  }
}

// A header column: its name (x, y or t) and what one of its units is in SI; 0 when unknown.
double columnUnit(std::string_view column, char name) {
  if (column.empty() || std::tolower(static_cast<unsigned char>(column[0])) != name) return 0;
  std::string unit(column.substr(1));
  for (char& c : unit) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (name == 't') {
    if (unit == "" || unit == "_s") return 1;
    if (unit == "_ms") return 1e-3;
    return 0;
  }
  if (unit == "" || unit == "_m") return 1;
  if (unit == "_cm") return 1e-2;
  if (unit == "_mm") return 1e-3;
  if (unit == "_in") return 0.0254;
  return 0;
}

}  // namespace

Drawing parseCsvPoints(const std::string& text, const std::string& file,
                       const ImportOptions& options) {
  double xUnit = 1, yUnit = 1, tUnit = 1;
  std::size_t columns = 0;  // 2 or 3 once known
  bool first = true;
  SubPath path;
  std::vector<Vec2> points;
  std::string_view rest = text;
  std::size_t lineNumber = 0;
  PieceBudget budget(file);
  while (!rest.empty()) {
    const std::size_t newline = rest.find('\n');
    std::string_view row = rest.substr(0, newline);
    rest = newline == std::string_view::npos ? std::string_view{} : rest.substr(newline + 1);
    const std::string where = fileLine(file, ++lineNumber);
    if (!row.empty() && row.back() == '\r') row.remove_suffix(1);
    const std::size_t begin = row.find_first_not_of(" \t");
    if (begin == std::string_view::npos || row[begin] == '#') continue;
    const std::vector<std::string_view> cells = fields(row);
    if (cells.size() != 2 && cells.size() != 3)
      throw Error(where + ": " + std::to_string(cells.size()) + " columns: a row is x,y or x,y,t");
    // A header: the first row when it begins with a letter.
    if (first && std::isalpha(static_cast<unsigned char>(cells[0].empty() ? '0' : cells[0][0]))) {
      first = false;
      xUnit = columnUnit(cells[0], 'x');
      yUnit = columnUnit(cells[1], 'y');
      tUnit = cells.size() == 3 ? columnUnit(cells[2], 't') : 1;
      if (xUnit == 0 || yUnit == 0 || tUnit == 0)
        throw Error(where + ": header \"" + printable(row) +
                    "\": the columns are x, y and optionally t, each with an optional unit " +
                    "(x_m, x_cm, x_mm, x_in; y likewise; t_s, t_ms)");
      columns = cells.size();
      continue;
    }
    first = false;
    if (columns == 0) columns = cells.size();
    if (cells.size() != columns)
      throw Error(where + ": " + std::to_string(cells.size()) +
                  " columns where the rows above have " + std::to_string(columns));
    const Vec2 raw(finiteNumber(cells[0], where, "x"), finiteNumber(cells[1], where, "y"));
    const Vec2 unit(options.scale > 0 ? options.scale : xUnit,
                    options.scale > 0 ? options.scale : yUnit);
    const Vec2 p = fileToMetres(raw, unit, options.origin, where, "the point");
    if (!points.empty() && p == points.back())
      throw Error(where + ": (" + fmt(raw.x()) + ", " + fmt(raw.y()) +
                  ") repeats the point before it: each step must have length");
    if (!points.empty()) budget.take(1, "line " + std::to_string(lineNumber));
    points.push_back(p);
    if (columns == 3) {
      const double t = finiteNumber(cells[2], where, "t") * tUnit;
      if (!path.times.empty() && !(t > path.times.back()))
        throw Error(where + ": t = " + fmt(t) + " s must be later than the row before's " +
                    fmt(path.times.back()) + " s: taught times increase");
      path.times.push_back(t);
    }
    if (path.where.empty()) path.where = "line " + std::to_string(lineNumber);
  }
  if (points.size() < 2)
    throw Error(printable(file, 200) + ": " + std::to_string(points.size()) +
                " point(s): a path needs at least 2");
  path.start = points.front();
  for (std::size_t i = 1; i < points.size(); ++i)
    path.pieces.push_back({PathPiece::Kind::Line, points[i], Vec2::Zero(), true});
  Drawing drawing;
  drawing.paths.push_back(std::move(path));
  return drawing;
}

Drawing readCsvPoints(const std::string& file, const ImportOptions& options) {
  return parseCsvPoints(readFile(file), file, options);
}

}  // namespace trajlab
