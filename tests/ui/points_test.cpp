// The Points & knots dock (ui/points/): a point edited in the table changes the scenario's path
// and Undo restores it exactly; bad values are refused with the scenario file's own message;
// rows pasted from a spreadsheet become the path's points (cm → m), a malformed paste names its
// line, column and value and changes nothing; Ctrl+C gives tab-separated text with a header; the
// knots table shows the shown plan's knots; the canvas's selected vertex and the table's row
// follow each other; the dock fits the window at 1366×768 and 1920×1080 (screenshots).

#include <QClipboard>
#include <QHeaderView>
#include <QLineEdit>
#include <QTableView>
#include <nlohmann/json.hpp>

#include "points/knot_table_model.h"
#include "points/path_points_model.h"
#include "points/points_panel.h"
#include "scenario/scenario_file.h"
#include "screenshot.h"
#include "shared/display_units.h"
#include "window_fixture.h"

namespace trajlab {
namespace {

class PointsTest : public WindowTest {
 protected:
  PointsPanel* panel() { return window->points(); }
  PathPointsModel* points() { return panel()->pointsModel(); }
  const PathSpec& path() { return project()->scenario().path; }
  // Puts a polyline through `p` [m] on the project, as one edit, and lets it plan.
  void setPolyline(const std::vector<Vec2>& p) {
    Scenario s = project()->scenario();
    s.path.points = p;
    project()->edit(s, "polyline");
    settle();
  }
  // Types `text` into cell (row, column) of the points table, as its editor commits it.
  void type(int row, int column, const QString& text) {
    points()->setData(points()->index(row, column), text);
    settle();
  }
  // Pastes `text` from the clipboard over the rows `first` … `last` of the points table (none
  // selected when first < 0).
  void paste(const QString& text, int first, int last) {
    QApplication::clipboard()->setText(text);
    QTableView* view = panel()->pointsView();
    view->clearSelection();
    for (int r = first; r >= 0 && r <= last; ++r)
      view->selectionModel()->select(points()->index(r, 0),
                                     QItemSelectionModel::Select | QItemSelectionModel::Rows);
    QTest::keySequence(view, QKeySequence::Paste);
    settle();
  }
  // The message a scenario file gets for the paper example's point `index` set to `value` (a JSON
  // value), in display units, without the file's name.
  QString fileMessage(int index, int coordinate, const nlohmann::json& value) {
    nlohmann::json file = nlohmann::json::parse(scenarioToJson(project()->scenario()));
    file["path"]["points"][index][coordinate] = value;
    try {
      parseScenario(file.dump(), "f.json");
    } catch (const ScenarioError& e) {
      return inDisplayUnits(e.problems().front().substr(std::string("f.json: ").size()));
    }
    ADD_FAILURE() << "the file took " << value.dump();
    return {};
  }
};

TEST_F(PointsTest, EditingAPointsXChangesThePathAndUndoRestoresItExactly) {
  setPolyline({{0.45, 0.2}, {0.5, 0.0}, {0.45, -0.2}});
  const Scenario before = project()->scenario();
  ASSERT_EQ(points()->rowCount(), 3);
  EXPECT_EQ(points()->index(1, PathPointsModel::X).data().toString(), "50");
  // Typed into the cell's editor, as a user does (double-click, type, Enter).
  QTableView* view = panel()->pointsView();
  const QModelIndex cell = points()->index(1, PathPointsModel::X);
  view->setCurrentIndex(cell);
  view->edit(cell);
  auto* editor = view->findChild<QLineEdit*>();
  ASSERT_NE(editor, nullptr);
  editor->selectAll();
  QTest::keyClicks(editor, "42.5");
  QTest::keyClick(editor, Qt::Key_Return);
  settle();
  EXPECT_EQ(path().points[1], Vec2(0.425, 0.0));
  EXPECT_EQ(path().points[0], before.path.points[0]);
  EXPECT_EQ(points()->index(1, PathPointsModel::X).data().toString(), "42.5");
  EXPECT_EQ(panel()->message(), "");
  // The arc length at each point follows.
  EXPECT_DOUBLE_EQ(
      points()->index(1, PathPointsModel::ArcLength).data(PathPointsModel::ValueRole).toDouble(),
      100 * (Vec2(0.425, 0.0) - Vec2(0.45, 0.2)).norm());
  // Ctrl+Z in the table: the window's Undo.
  panel()->pointsView()->setFocus();
  QTest::keySequence(panel()->pointsView(), QKeySequence::Undo);
  settle();
  EXPECT_TRUE(project()->scenario() == before);
  EXPECT_EQ(path().points, before.path.points);
  EXPECT_EQ(points()->index(1, PathPointsModel::X).data().toString(), "50");
}

TEST_F(PointsTest, BadValuesAreRefusedWithTheScenarioFilesMessage) {
  setPolyline({{0.45, 0.2}, {0.5, 0.0}, {0.45, -0.2}});
  const Scenario before = project()->scenario();
  const int steps = project()->undoStack()->count();
  // Text, NaN, beyond ±1000 m, a repeated point: each as the file says it, nothing changed.
  type(1, PathPointsModel::Y, "abc");
  EXPECT_EQ(panel()->message(), fileMessage(1, 1, "abc"));
  EXPECT_TRUE(panel()->message().contains("path.points[1]")) << panel()->message().toStdString();
  type(1, PathPointsModel::Y, "nan");
  EXPECT_EQ(panel()->message(), fileMessage(1, 1, "nan"));
  type(1, PathPointsModel::X, "200000");  // cm: 2000 m
  EXPECT_EQ(panel()->message(), fileMessage(1, 0, 2000.0));
  EXPECT_EQ(project()->undoStack()->count(), steps);
  EXPECT_TRUE(project()->scenario() == before);
  // Point 1 moved onto point 0: the file's "repeats the previous point".
  type(1, PathPointsModel::X, "45");
  EXPECT_EQ(panel()->message(), "");
  type(1, PathPointsModel::Y, "20");
  EXPECT_EQ(panel()->message(), fileMessage(1, 1, 0.2));
  EXPECT_TRUE(panel()->message().contains("repeats")) << panel()->message().toStdString();
  EXPECT_EQ(path().points[1], Vec2(0.45, 0.0));
  EXPECT_EQ(project()->undoStack()->count(), steps + 1);  // the x edit only
}

TEST_F(PointsTest, DeletingBelowTwoPointsIsRefusedWithTheFilesMessage) {
  const Scenario before = project()->scenario();  // the paper's line: two points
  ASSERT_EQ(points()->rowCount(), 2);
  panel()->pointsView()->selectRow(1);
  QTest::keyClick(panel()->pointsView(), Qt::Key_Delete);
  settle();
  EXPECT_EQ(panel()->message(), "path.points has 1 point(s): a polyline needs at least 2");
  EXPECT_TRUE(project()->scenario() == before);
  // Insert, then Delete: a point halfway, then the two again.
  panel()->pointsView()->setCurrentIndex(points()->index(0, 0));
  QTest::keyClick(panel()->pointsView(), Qt::Key_Insert);
  settle();
  ASSERT_EQ(path().points.size(), 3u);
  EXPECT_EQ(path().points[1], (before.path.points[0] + before.path.points[1]) / 2);
  panel()->pointsView()->selectRow(1);
  QTest::keyClick(panel()->pointsView(), Qt::Key_Delete);
  settle();
  EXPECT_EQ(path().points, before.path.points);
}

TEST_F(PointsTest, ThreeRowsPastedFromATsvBecomeThePathInMetres) {
  setPolyline({{0.45, 0.2}, {0.5, 0.0}, {0.45, -0.2}, {0.4, -0.25}});
  // Ctrl+A then Ctrl+V: the whole path.
  QApplication::clipboard()->setText("x [cm]\ty [cm]\n40\t10\n45.5\t0\n40\t-12.5\n");
  panel()->pointsView()->selectAll();
  QTest::keySequence(panel()->pointsView(), QKeySequence::Paste);
  settle();
  EXPECT_EQ(panel()->message(), "");
  EXPECT_EQ(path().points, (std::vector<Vec2>{{0.4, 0.1}, {0.455, 0.0}, {0.4, -0.125}}));
  EXPECT_EQ(points()->rowCount(), 3);
  // One undo step.
  project()->undoStack()->undo();
  settle();
  EXPECT_EQ(path().points.size(), 4u);
  // Comma-separated without a header, with a third column (s, ignored), over rows 1 and 2.
  paste("44,5,0\r\n46,-5,10\r\n", 1, 2);
  EXPECT_EQ(path().points,
            (std::vector<Vec2>{{0.45, 0.2}, {0.44, 0.05}, {0.46, -0.05}, {0.4, -0.25}}));
  // One row selected: the pasted rows overwrite from it on, past the end they are appended.
  paste("41\t-30\n42\t-35\n", 3, 3);
  EXPECT_EQ(path().points.size(), 5u);
  EXPECT_EQ(path().points[4], Vec2(0.42, -0.35));
}

TEST_F(PointsTest, AMalformedPasteNamesLineColumnAndValueAndChangesNothing) {
  setPolyline({{0.45, 0.2}, {0.5, 0.0}, {0.45, -0.2}});
  const Scenario before = project()->scenario();
  const int steps = project()->undoStack()->count();
  const auto refused = [&](const QString& text) {
    paste(text, 0, 2);
    EXPECT_TRUE(project()->scenario() == before) << text.toStdString();
    EXPECT_EQ(project()->undoStack()->count(), steps);
    return panel()->message().toStdString();
  };
  // Not a number: its line (the header is line 1), column and value, and the file's rule.
  std::string m = refused("x [cm]\ty [cm]\n40\t10\n45\tabc\n40\t-10\n");
  EXPECT_NE(m.find("line 3, column y [cm] = \"abc\""), std::string::npos) << m;
  EXPECT_NE(m.find("path.points[1]"), std::string::npos) << m;
  // A repeated point: its line and the file's rule.
  m = refused("40\t10\n40\t10\n");
  EXPECT_NE(m.find("line 2: path.points[1]"), std::string::npos) << m;
  EXPECT_NE(m.find("repeats the previous point"), std::string::npos) << m;
  // Beyond ±1000 m.
  m = refused("40\t10\n1e6\t10\n");
  EXPECT_NE(m.find("line 2: path.points[1]"), std::string::npos) << m;
  // One value in a row.
  m = refused("40\t10\n45\n");
  EXPECT_NE(m.find("line 2 has 1 value(s) (\"45\")"), std::string::npos) << m;
}

TEST_F(PointsTest, CopyGivesTabSeparatedTextWithAHeaderRow) {
  setPolyline({{0.45, 0.2}, {0.5, 0.0}, {0.45, -0.2}});
  QTableView* view = panel()->pointsView();
  view->selectionModel()->select(QItemSelection(points()->index(0, PathPointsModel::X),
                                                points()->index(1, PathPointsModel::Y)),
                                 QItemSelectionModel::ClearAndSelect);
  QTest::keySequence(view, QKeySequence::Copy);
  EXPECT_EQ(QApplication::clipboard()->text(), "x [cm]\ty [cm]\n45\t20\n50\t0\n");
  // The whole points table, s included; pasted back, the path stays the same.
  view->selectAll();
  QTest::keySequence(view, QKeySequence::Copy);
  const QString all = QApplication::clipboard()->text();
  EXPECT_EQ(all.section('\n', 0, 1), "x [cm]\ty [cm]\ts [cm]\n45\t20\t0");
  const auto before = path().points;
  QTest::keySequence(view, QKeySequence::Paste);
  settle();
  EXPECT_EQ(path().points, before);
  // The knots: the time column of the first two knots.
  QTableView* knots = panel()->knotsView();
  knots->selectionModel()->select(QItemSelection(knots->model()->index(0, KnotTableModel::Time),
                                                 knots->model()->index(1, KnotTableModel::Time)),
                                  QItemSelectionModel::ClearAndSelect);
  QTest::keySequence(knots, QKeySequence::Copy);
  EXPECT_EQ(QApplication::clipboard()->text(),
            QString("t [s]\n0\n%1\n").arg(shown().prepared.knots.time[1], 0, 'g', 10));
}

TEST_F(PointsTest, TheKnotsTableShowsThePlansKnots) {
  const auto expectKnots = [&] {
    const KnotSet& knots = shown().prepared.knots;
    const KnotTableModel* model = panel()->knotsModel();
    ASSERT_EQ(model->rowCount(), static_cast<int>(knots.time.size()));
    for (int k = 0; k < model->rowCount(); ++k) {
      const auto value = [&](int column) {
        return model->index(k, column).data(KnotTableModel::ValueRole).toDouble();
      };
      EXPECT_EQ(value(KnotTableModel::Time), knots.time[k]) << k;
      EXPECT_DOUBLE_EQ(value(KnotTableModel::X), 100 * knots.point[k].x()) << k;
      EXPECT_DOUBLE_EQ(value(KnotTableModel::Y), 100 * knots.point[k].y()) << k;
      EXPECT_DOUBLE_EQ(value(KnotTableModel::Theta1), radToDeg(knots.q[k][0])) << k;
      EXPECT_DOUBLE_EQ(value(KnotTableModel::Theta2), radToDeg(knots.q[k][1])) << k;
    }
  };
  expectKnots();
  EXPECT_EQ(panel()->knotsModel()->rowCount(), 9);  // the paper's n = 8
  setSpin(window->parameters()->segmentsField(), 12);
  EXPECT_EQ(panel()->knotsModel()->rowCount(), 13);
  expectKnots();
}

TEST_F(PointsTest, TheCanvasesSelectedVertexAndTheTablesRowFollowEachOther) {
  setPolyline({{0.45, 0.2}, {0.5, 0.0}, {0.45, -0.2}});
  WorkspaceCanvas* canvas = window->canvas();
  canvas->setTool(WorkspaceCanvas::Tool::Select);
  const QPoint at = canvas->toScreen(path().points[2]).toPoint();
  QTest::mousePress(canvas, Qt::LeftButton, {}, at);
  QTest::mouseRelease(canvas, Qt::LeftButton, {}, at);
  settle();
  EXPECT_EQ(panel()->pointsView()->currentIndex().row(), 2);
  // The table's row selects the canvas's vertex: the canvas's Delete deletes that one.
  panel()->pointsView()->setCurrentIndex(points()->index(0, PathPointsModel::Y));
  canvas->deleteSelection();
  settle();
  EXPECT_EQ(path().points, (std::vector<Vec2>{{0.5, 0.0}, {0.45, -0.2}}));
}

TEST_F(PointsTest, AnArcShowsItsCentreRadiusAndAnglesEditable) {
  Scenario s = project()->scenario();
  s.path = PathSpec{};
  s.path.type = PathSpec::Type::Arc;
  s.path.center = {0.4, 0.0};
  s.path.radius = 0.1;
  s.path.startDeg = -60;
  s.path.endDeg = 60;
  project()->edit(s, "arc");
  settle();
  ASSERT_EQ(points()->layout(), PathPointsModel::Layout::Arc);
  ASSERT_EQ(points()->rowCount(), 1);
  EXPECT_EQ(points()->index(0, PathPointsModel::Radius).data().toString(), "10");
  type(0, PathPointsModel::Radius, "12");
  EXPECT_EQ(path().radius, 0.12);
  type(0, PathPointsModel::End, "45");
  EXPECT_EQ(path().endDeg, 45);
  type(0, PathPointsModel::Radius, "-1");
  EXPECT_TRUE(panel()->message().startsWith("path.radius = ")) << panel()->message().toStdString();
  EXPECT_EQ(path().radius, 0.12);
}

// The dock raised in Draw & tune at a projector's 1366×768 and at 1920×1080: inside the window,
// both tables with rows to see. Written to $TRAJLAB_SCREENSHOT_DIR when it is set.
TEST_F(PointsTest, TheDockFitsAt1366x768And1920x1080) {
  setPolyline({{0.45, 0.2}, {0.5, 0.0}, {0.45, -0.2}, {0.4, -0.25}});
  window->showWorkspace("draw");
  paste("40\t10\n45\tabc\n", 0, 3);  // a refusal on the message line
  ASSERT_FALSE(panel()->message().isEmpty());
  for (const QSize size : {QSize(1366, 768), QSize(1920, 1080)}) {
    window->resize(size);
    ASSERT_TRUE(window->raiseDock("points"));
    QTest::qWait(20);  // the layouts settle (nothing is asserted on time)
    QDockWidget* dock = window->findChild<QDockWidget*>("points");
    ASSERT_TRUE(dock->isVisible());
    EXPECT_TRUE(window->rect().contains(QRect(dock->mapTo(window.get(), QPoint()), dock->size())));
    for (QTableView* view : {panel()->pointsView(), panel()->knotsView()})
      EXPECT_GE(view->viewport()->height(), 4 * view->verticalHeader()->defaultSectionSize());
    saveScreenshot(window.get(), QString("points-%1x%2.png").arg(size.width()).arg(size.height()));
  }
}
}  // namespace
}  // namespace trajlab
