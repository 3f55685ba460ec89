#include "points/path_points_model.h"

#include <QRegularExpression>
#include <cmath>

#include "points/path_edit.h"
#include "points/table_text.h"

namespace trajlab {

namespace {

// The layout of a path's rows.
PathPointsModel::Layout layoutOf(const PathSpec& path) {
  if (path.type == PathSpec::Type::Polyline || path.type == PathSpec::Type::Freehand)
    return PathPointsModel::Layout::Points;
  if (path.type == PathSpec::Type::Arc) return PathPointsModel::Layout::Arc;
  return PathPointsModel::Layout::None;
}

// The arc length at each point along the straight segments between them [m].
std::vector<double> arcLengthsOf(const std::vector<Vec2>& points) {
  std::vector<double> s;
  for (std::size_t i = 0; i < points.size(); ++i)
    s.push_back(i == 0 ? 0.0 : s.back() + (points[i] - points[i - 1]).norm());
  return s;
}

// Points [m] as the JSON of "path.points", each coordinate's JSON given.
std::string pointListJson(const std::vector<std::pair<std::string, std::string>>& xy) {
  std::vector<std::string> items;
  for (const auto& [x, y] : xy) items.push_back(arrayJson({x, y}));
  return arrayJson(items);
}
std::pair<std::string, std::string> pointJson(const Vec2& p) {
  return {numberJson(p.x()), numberJson(p.y())};
}

}  // namespace

PathPointsModel::PathPointsModel(QObject* parent) : QAbstractTableModel(parent) {}

void PathPointsModel::setScenario(const Scenario& scenario) {
  const Layout layout = layoutOf(scenario.path);
  const std::size_t points = layout == Layout::Points ? scenario.path.points.size() : 0;
  const bool same = layout == layout_ && (layout != Layout::Points || points == arcLengths_.size());
  if (!same) beginResetModel();
  scenario_ = scenario;
  layout_ = layout;
  arcLengths_ =
      layout == Layout::Points ? arcLengthsOf(scenario.path.points) : std::vector<double>{};
  if (!same) return endResetModel();
  if (rowCount() > 0) emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
}

int PathPointsModel::rowCount(const QModelIndex& parent) const {
  if (parent.isValid()) return 0;
  return layout_ == Layout::Points ? static_cast<int>(arcLengths_.size())
         : layout_ == Layout::Arc  ? 1
                                   : 0;
}

int PathPointsModel::columnCount(const QModelIndex& parent) const {
  if (parent.isValid()) return 0;
  return layout_ == Layout::Arc ? int{ArcColumns} : int{PointColumns};
}

double PathPointsModel::value(int row, int column) const {
  const PathSpec& p = scenario_.path;
  if (layout_ == Layout::Points) {
    const Vec2& point = p.points[static_cast<std::size_t>(row)];
    const double m = column == X   ? point.x()
                     : column == Y ? point.y()
                                   : arcLengths_[static_cast<std::size_t>(row)];
    return m * kCmPerM;
  }
  switch (column) {
    case CenterX:
      return p.center.x() * kCmPerM;
    case CenterY:
      return p.center.y() * kCmPerM;
    case Radius:
      return p.radius * kCmPerM;
    case Start:
      return p.startDeg;
    case End:
      return p.endDeg;
    default:
      return NAN;
  }
}

std::pair<std::string, double> PathPointsModel::keyOf(int row, int column) const {
  if (layout_ == Layout::Points) {
    if (column == ArcLength) return {};
    return {"path.points." + std::to_string(row) + "." + std::to_string(column), kCmPerM};
  }
  switch (column) {
    case CenterX:
      return {"path.center.0", kCmPerM};
    case CenterY:
      return {"path.center.1", kCmPerM};
    case Radius:
      return {"path.radius", kCmPerM};
    case Start:
      return {"path.start_deg", 1.0};
    case End:
      return {"path.end_deg", 1.0};
    default:
      return {};
  }
}

QVariant PathPointsModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid()) return {};
  const bool direction = layout_ == Layout::Arc && index.column() == Direction;
  switch (role) {
    case Qt::DisplayRole:
    case Qt::EditRole:
      if (direction) return scenario_.path.ccw ? tr("counter-clockwise") : tr("clockwise");
      return role == Qt::DisplayRole ? shownNumber(value(index.row(), index.column()))
                                     : copiedNumber(value(index.row(), index.column()));
    case ValueRole:
      return direction ? QVariant() : QVariant(value(index.row(), index.column()));
    case Qt::TextAlignmentRole:
      return direction ? QVariant() : QVariant(Qt::AlignRight | Qt::AlignVCenter);
    default:
      return {};
  }
}

Qt::ItemFlags PathPointsModel::flags(const QModelIndex& index) const {
  Qt::ItemFlags f = QAbstractTableModel::flags(index);
  if (index.isValid() && !keyOf(index.row(), index.column()).first.empty()) f |= Qt::ItemIsEditable;
  return f;
}

QVariant PathPointsModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role == Qt::ToolTipRole && orientation == Qt::Horizontal && layout_ == Layout::Points &&
      section == ArcLength)
    return tr(
        "Arc length at the point along the straight segments between the points (a "
        "freehand stroke: as drawn, before smoothing); not editable");
  if (role != Qt::DisplayRole) return {};
  if (orientation == Qt::Vertical) return section;
  if (layout_ == Layout::Arc) {
    static const char* const labels[] = {"centre x [cm]", "centre y [cm]", "radius [cm]",
                                         "start [°]",     "end [°]",       "direction"};
    return tr(labels[section]);
  }
  static const char* const labels[] = {"x [cm]", "y [cm]", "s [cm]"};
  return tr(labels[section]);
}

bool PathPointsModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (role != Qt::EditRole || !index.isValid()) return false;
  const auto [key, perSi] = keyOf(index.row(), index.column());
  if (key.empty()) return false;
  const QString text = value.toString();
  // The text the cell shows, given back unchanged: no edit (it is rounded to ten digits).
  if (text.trimmed() == data(index, Qt::EditRole).toString()) return false;
  const CheckedEdit edit = checkPathEdit(scenario_, {{key, cellJson(text, perSi)}});
  if (!edit.problem.isEmpty()) {
    emit refused(edit.problem);
    return false;
  }
  const QString what = headerData(index.column(), Qt::Horizontal).toString();
  emit edited(edit.scenario, layout_ == Layout::Points
                                 ? tr("Edit point %1 %2").arg(index.row()).arg(what)
                                 : tr("Edit arc %1").arg(what));
  return true;
}

void PathPointsModel::editPoints(const std::vector<Vec2>& points, const QString& text) {
  std::vector<std::pair<std::string, std::string>> xy;
  for (const Vec2& p : points) xy.push_back(pointJson(p));
  const CheckedEdit edit = checkPathEdit(scenario_, {{"path.points", pointListJson(xy)}});
  if (!edit.problem.isEmpty()) return emit refused(edit.problem);
  emit edited(edit.scenario, text);
}

void PathPointsModel::insertPoint(int row) {
  if (layout_ != Layout::Points)
    return emit refused(tr("Only a polyline's or a freehand stroke's points can be inserted"));
  std::vector<Vec2> points = scenario_.path.points;
  if (points.size() < 2) return;
  const std::size_t at =
      static_cast<std::size_t>(std::clamp(row, 0, static_cast<int>(points.size()) - 2));
  points.insert(points.begin() + static_cast<std::ptrdiff_t>(at) + 1,
                (points[at] + points[at + 1]) / 2);
  editPoints(points, tr("Insert point %1").arg(at + 1));
}

void PathPointsModel::removePoints(int first, int count) {
  if (layout_ != Layout::Points)
    return emit refused(tr("Only a polyline's or a freehand stroke's points can be deleted"));
  if (count <= 0) return;
  std::vector<Vec2> points = scenario_.path.points;
  points.erase(points.begin() + first, points.begin() + first + count);
  editPoints(points, count == 1 ? tr("Delete point %1").arg(first)
                                : tr("Delete points %1–%2").arg(first).arg(first + count - 1));
}

void PathPointsModel::pastePoints(int first, int count, const QString& text) {
  if (layout_ != Layout::Points)
    return emit refused(
        tr("Paste takes the points of a polyline or a freehand stroke; an arc's "
           "values are typed into its row"));
  const PastedRows pasted = parsePastedRows(text);
  if (pasted.rows.empty()) return emit refused(tr("Paste refused: the clipboard holds no rows"));
  // The points before and after the replaced ones as they are, the pasted ones as their text.
  const std::vector<Vec2>& points = scenario_.path.points;
  std::vector<std::pair<std::string, std::string>> xy;
  for (int i = 0; i < first; ++i) xy.push_back(pointJson(points[static_cast<std::size_t>(i)]));
  for (std::size_t r = 0; r < pasted.rows.size(); ++r) {
    const QStringList& fields = pasted.rows[r];
    if (fields.size() < 2 || fields.size() > 3)
      return emit refused(
          tr("Paste refused: line %1 has %2 value(s) (\"%3\"): a point takes x and y [cm], and "
             "optionally s [cm], which is ignored")
              .arg(pasted.lines[r])
              .arg(fields.size())
              .arg(fields.join(", ")));
    xy.push_back({cellJson(fields[X], kCmPerM), cellJson(fields[Y], kCmPerM)});
  }
  for (std::size_t i = static_cast<std::size_t>(first + count); i < points.size(); ++i)
    xy.push_back(pointJson(points[i]));
  const CheckedEdit edit = checkPathEdit(scenario_, {{"path.points", pointListJson(xy)}});
  if (edit.problem.isEmpty())
    return emit edited(edit.scenario, pasted.rows.size() == 1
                                          ? tr("Paste 1 point")
                                          : tr("Paste %1 points").arg(pasted.rows.size()));

  // The problem's point, when it is a pasted one: its line, and the first cell that is not a
  // number with its column and value.
  static const QRegularExpression pointIndex(R"(path\.points\[(\d+)\])");
  const QRegularExpressionMatch m = pointIndex.match(edit.problem);
  const long r = m.hasMatch() ? m.captured(1).toLong() - first : -1;
  QString where;
  if (r >= 0 && r < static_cast<long>(pasted.rows.size())) {
    const QStringList& fields = pasted.rows[static_cast<std::size_t>(r)];
    where = tr("line %1").arg(pasted.lines[static_cast<std::size_t>(r)]);
    for (int c : {X, Y})
      if (!cellValue(fields[c])) {
        where +=
            tr(", column %1 = \"%2\"").arg(headerData(c, Qt::Horizontal).toString(), fields[c]);
        break;
      }
    where += ": ";
  }
  emit refused(tr("Paste refused: %1%2").arg(where, edit.problem));
}

}  // namespace trajlab
