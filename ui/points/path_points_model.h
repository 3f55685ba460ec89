#pragma once
// The path's points as a table, in the window's display units: for a polyline or a freehand
// stroke a row per point (x, y [cm] and the arc length s [cm] along the points), for an arc one
// row (centre x, y, radius [cm], start and end angles [°], direction). Edits of a cell, inserted
// and deleted points and pasted rows leave as whole scenarios (`edited`, undoable by the
// project), checked as a scenario file is (points/path_edit.h); a refused one changes nothing
// and says why (`refused`). The model shows the scenario it is given, never its own edits.

#include <QAbstractTableModel>

#include "scenario/scenario.h"

namespace trajlab {

class PathPointsModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  // What the rows are: the path's points, its one arc, or nothing editable (another kind).
  enum class Layout { Points, Arc, None };
  // The columns of each layout.
  enum PointColumn : int { X, Y, ArcLength, PointColumns };
  enum ArcColumn : int { CenterX, CenterY, Radius, Start, End, Direction, ArcColumns };
  // The role of a cell's value as a number in its column's unit (display units).
  static constexpr int ValueRole = Qt::UserRole;

  explicit PathPointsModel(QObject* parent = nullptr);

  // Shows `scenario`'s path: in place (dataChanged) when it has as many rows of the same layout.
  void setScenario(const Scenario& scenario);
  Layout layout() const { return layout_; }

  // Inserts a point halfway between point `row` and the next (the last two points: before the
  // last).
  void insertPoint(int row);
  // Deletes points first … first + count − 1.
  void removePoints(int first, int count);
  // Replaces points first … first + count − 1 by the rows of `text` (points/table_text.h: x, y and
  // optionally s, which is ignored, in the header's units); count 0 inserts them before `first`.
  void pastePoints(int first, int count, const QString& text);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 signals:
  void edited(const trajlab::Scenario& scenario, const QString& text);
  void refused(const QString& problem);

 private:
  // The value of a cell in its display unit; NaN for none (the direction).
  double value(int row, int column) const;
  // The scenario key a cell sets and its display units per SI unit; an empty key: read-only.
  std::pair<std::string, double> keyOf(int row, int column) const;
  // Checks the points against the file's rules and emits `edited` (`text`) or `refused`.
  void editPoints(const std::vector<Vec2>& points, const QString& text);

  Scenario scenario_;
  Layout layout_ = Layout::None;
  std::vector<double> arcLengths_;  // at each point [m], Points layout
};

}  // namespace trajlab
