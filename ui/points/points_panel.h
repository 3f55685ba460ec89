#pragma once
// The "Points and knots" dock: the path's points as numbers (points/path_points_model.h), editable
// by typing, Insert / Delete and pasting rows from a spreadsheet, each one undoable edit of the
// project; beside them (under them in a dock taller than wide) the knots of the shown plan
// (points/knot_table_model.h), read-only. Ctrl+C copies the selected cells of either table as
// tab-separated text with a header row; Ctrl+V pastes rows into the points (over the selected rows,
// all of them when all are selected; from the current row on when one is; appended when none is). A
// refused edit changes nothing and its reason stays on the line under the points.

#include <QWidget>

class QLabel;
class QPushButton;
class QSplitter;
class QTableView;

namespace trajlab {

class KnotTableModel;
class PathPointsModel;
class Planning;
class Project;

class PointsPanel : public QWidget {
  Q_OBJECT
 public:
  PointsPanel(Project* project, Planning* planning, QWidget* parent = nullptr);

  PathPointsModel* pointsModel() const { return points_; }
  KnotTableModel* knotsModel() const { return knots_; }
  QTableView* pointsView() const { return pointsView_; }
  QTableView* knotsView() const { return knotsView_; }
  // The last refusal ("" after an edit that was taken).
  QString message() const;

  // Copies the selected cells of `view` (one of the two) to the clipboard.
  void copySelection(QTableView* view);
  // Pastes the clipboard's rows into the points, as Ctrl+V does.
  void paste();
  // Deletes the selected points (Delete), or inserts one after the current (Insert).
  void deleteSelectedPoints();
  void insertPoint();

  // Selects point `index` (−1: none) without emitting pointSelected (the canvas's selection).
  void selectPoint(int index);

 signals:
  // The user made point `index` the current one (−1: none).
  void pointSelected(int index);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void showScenario();
  void showPlans();
  void showMessage(const QString& text);

  Project* project_;
  Planning* planning_;
  PathPointsModel* points_;
  KnotTableModel* knots_;
  QTableView* pointsView_;
  QTableView* knotsView_;
  QLabel* pointsCaption_;
  QLabel* knotsCaption_;
  QLabel* message_;
  QSplitter* splitter_;
  QPushButton* insert_;
  QPushButton* delete_;
  bool selecting_ = false;  // selectPoint is selecting: no pointSelected
};

}  // namespace trajlab
