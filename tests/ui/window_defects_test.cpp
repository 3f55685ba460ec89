// Issue 21's small defects of the window: each test is named after what broke, and checks values.

#include <QAbstractItemModel>
#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>
#include <QLabel>
#include <QMainWindow>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QStatusBar>
#include <QStyle>
#include <QTableView>

#include "common/limits.h"
#include "compare/comparison_table.h"
#include "pipeline/knots_for_accuracy.h"
#include "plan/method.h"
#include "project/examples.h"
#include "screenshot.h"
#include "sweep/sweep_job.h"
#include "sweep/sweep_panel.h"
#include "window/window_geometry.h"
#include "window_fixture.h"

namespace trajlab {
namespace {

class WindowDefectsTest : public WindowTest {
 protected:
  void activate() {
    window->activateWindow();
    QApplication::setActiveWindow(window.get());
    QApplication::processEvents();
  }
  // The status bar's permanent labels (cursor, plan), joined.
  QString statusLabels() {
    QStringList texts;
    for (const QLabel* l : window->statusBar()->findChildren<QLabel*>()) texts << l->text();
    return texts.join(" | ");
  }
  // Saves the project with the view as it is to NAME in the test's folder, then opens it again
  // after File ▸ New.
  void saveAndReopen(const QString& name) {
    const QString file = dir.filePath(name);
    ASSERT_TRUE(window->saveTo(file));
    window->newProject();
    settle();
    ASSERT_TRUE(window->openFile(file));
    settle();
  }
  Scenario withSegments(int n) {
    Scenario s = project()->scenario();
    s.knots.segments = n;
    return s;
  }
};

// --- Examples open read-only ---

TEST_F(WindowDefectsTest, SaveOnAnExampleAsksWhereItWroteIntoTheExamplesFolder) {
  const QString example = QDir(examplesDir()).filePath("polyline-corner.json");
  const QByteArray shipped = readFile(example);
  ASSERT_FALSE(shipped.isEmpty());
  ASSERT_TRUE(window->openFile(example));
  EXPECT_TRUE(project()->isReadOnly());
  Scenario s = project()->scenario();
  s.knots.s = 2.5;
  project()->edit(s, "s");
  settle();

  // Save asks (Save as…), suggesting the example's name in the user's folder; cancelled, nothing
  // is written and the work stays unsaved.
  QAction* save = menuAction(*window, "&File", "&Save");
  ASSERT_NE(save, nullptr);
  dialogs->saveAnswer.clear();
  save->trigger();
  ASSERT_EQ(dialogs->saveSuggestions.size(), 1u);
  const QFileInfo suggested(dialogs->saveSuggestions[0]);
  EXPECT_EQ(suggested.fileName(), "polyline-corner.json");
  EXPECT_FALSE(isInExamples(suggested.absolutePath())) << suggested.absolutePath().toStdString();
  EXPECT_EQ(suggested.absolutePath(), QFileInfo(window->lastDir()).absoluteFilePath());
  EXPECT_TRUE(project()->isDirty());
  EXPECT_EQ(readFile(example), shipped);

  // Answered, the copy is the project's file from then on; the example is as shipped.
  const QString copy = dir.filePath("my-corner.json");
  dialogs->saveAnswer = copy;
  save->trigger();
  EXPECT_EQ(dialogs->saveSuggestions.size(), 2u);
  EXPECT_EQ(project()->fileName(), QFileInfo(copy).absoluteFilePath());
  EXPECT_FALSE(project()->isReadOnly());
  EXPECT_FALSE(project()->isDirty());
  EXPECT_EQ(readFile(example), shipped);
  EXPECT_TRUE(readFile(copy).contains("2.5"));
  // The copy saves in place, without asking.
  s.knots.s = 3;
  project()->edit(s, "s");
  save->trigger();
  EXPECT_EQ(dialogs->saveSuggestions.size(), 2u);
  EXPECT_FALSE(project()->isDirty());
}

TEST_F(WindowDefectsTest, SavingIntoTheExamplesFolderIsRefusedNamingTheRule) {
  const QString into = QDir(examplesDir()).filePath("mine.json");
  EXPECT_FALSE(window->saveTo(into));
  EXPECT_FALSE(QFileInfo::exists(into));
  ASSERT_EQ(dialogs->errors.size(), 1u);
  EXPECT_TRUE(dialogs->errors[0].contains("the built-in examples are read-only"))
      << dialogs->errors[0].toStdString();
}

// --- Cancel leaves stale marks ---

TEST_F(WindowDefectsTest, AfterCancelTheStatusKeptPlanningInTheBackgroundAndTable2WasNotStale) {
  project()->edit(withSegments(limits::kMaxStoredSegments), "n = 100000");
  ASSERT_TRUE(window->planning()->busy());
  EXPECT_TRUE(statusLabels().contains("planning in the background"))
      << statusLabels().toStdString();
  window->planning()->cancel();
  settle();
  EXPECT_FALSE(window->planning()->busy());
  EXPECT_TRUE(window->planning()->cancelled());
  EXPECT_FALSE(statusLabels().contains("planning in the background"))
      << statusLabels().toStdString();
  EXPECT_TRUE(statusLabels().contains("planning cancelled")) << statusLabels().toStdString();
  // Table 2 still holds the paper example's 8 segments: greyed, with the reason under it.
  EXPECT_TRUE(window->planning()->tableIsStale());
  EXPECT_EQ(window->planning()->table()->scenario.knots.segments, 8);
  EXPECT_TRUE(window->comparison()->note().contains("Not planned: planning cancelled"))
      << window->comparison()->note().toStdString();

  // The next plan clears both.
  project()->edit(withSegments(10), "n = 10");
  settle();
  EXPECT_FALSE(window->planning()->cancelled());
  EXPECT_FALSE(window->planning()->tableIsStale());
  EXPECT_FALSE(window->comparison()->note().contains("Not planned"));
  EXPECT_TRUE(statusLabels().contains("planned in")) << statusLabels().toStdString();
}

// --- The title follows the scenario ---

TEST_F(WindowDefectsTest, TheTitleKeptTheNameOfTheFirstEditAfterAFreehandStroke) {
  const QString paperName = QString::fromStdString(paperExample().name);
  EXPECT_TRUE(window->windowTitle().startsWith(paperName + "[*]"))
      << window->windowTitle().toStdString();
  drawLine(Vec2(0.40, 0.25), Vec2(0.42, -0.20));
  EXPECT_TRUE(window->windowTitle().startsWith("Drawn line[*]"))
      << window->windowTitle().toStdString();
  EXPECT_TRUE(window->isWindowModified());

  // A freehand stroke, as the mouse draws it.
  WorkspaceCanvas* canvas = window->canvas();
  canvas->setTool(WorkspaceCanvas::Tool::Freehand);
  const QPointF from = canvas->toScreen(Vec2(0.35, 0.20));
  mouse(canvas, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
  for (int i = 1; i <= 20; ++i)
    mouse(canvas, QEvent::MouseMove, canvas->toScreen(Vec2(0.35 + 0.005 * i, 0.20 - 0.01 * i)),
          Qt::NoButton, Qt::LeftButton);
  const QPointF to = canvas->toScreen(Vec2(0.45, 0.0));
  mouse(canvas, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
  settle();
  ASSERT_EQ(project()->scenario().path.type, PathSpec::Type::Freehand);
  EXPECT_TRUE(window->windowTitle().startsWith("Freehand stroke[*]"))
      << window->windowTitle().toStdString();
  EXPECT_TRUE(window->isWindowModified());

  // Undone to the start: the paper example's name, clean.
  project()->undoStack()->setIndex(0);
  settle();
  EXPECT_TRUE(window->windowTitle().startsWith(paperName + "[*]"))
      << window->windowTitle().toStdString();
  EXPECT_FALSE(window->isWindowModified());

  // Saved, the file's name.
  ASSERT_TRUE(window->saveTo(dir.filePath("mine.json")));
  EXPECT_TRUE(window->windowTitle().startsWith("mine.json[*]"))
      << window->windowTitle().toStdString();
}

// --- Redo's keys ---

TEST_F(WindowDefectsTest, CtrlYDidNotRedo) {
  setSpin(window->parameters()->sField(), 2.0);
  setSpin(window->parameters()->segmentsField(), 10);
  project()->undoStack()->setIndex(0);
  settle();
  ASSERT_EQ(project()->scenario().knots.s, paperExample().knots.s);
  ASSERT_EQ(project()->scenario().knots.segments, 8);
  activate();
  // On the window, and in a spin box whose value is committed (not being typed).
  QTest::keyClick(window.get(), Qt::Key_Y, Qt::ControlModifier);
  settle();
  EXPECT_EQ(project()->scenario().knots.s, 2.0);
  QDoubleSpinBox* spin = window->parameters()->sField()->spinBox();
  spin->setFocus();
  QTest::keyClick(spin, Qt::Key_Y, Qt::ControlModifier);
  settle();
  EXPECT_EQ(project()->scenario().knots.segments, 10);
  EXPECT_EQ(project()->undoStack()->index(), 2);
  // Ctrl+Shift+Z redoes as well.
  project()->undoStack()->setIndex(0);
  settle();
  QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  settle();
  EXPECT_EQ(project()->scenario().knots.s, 2.0);
}

// --- A restored view is fitted to the canvas ---

TEST_F(WindowDefectsTest, ARestoredViewCouldSitOffTheCanvas) {
  WorkspaceCanvas* canvas = window->canvas();
  // Saved looking 3 m away from the path (a valid view: within the file's ranges).
  canvas->setView(Vec2(3, 3), 400);
  ASSERT_FALSE(canvas->showsPath());
  saveAndReopen("far.json");
  EXPECT_TRUE(canvas->showsPath());
  EXPECT_LT(canvas->viewCenter().norm(), 1.0);

  // A view that shows part of the path (zoomed in on its first point) is kept as saved.
  const Vec2 first = project()->scenario().path.points.front();
  canvas->setView(first, 5000);
  ASSERT_TRUE(canvas->showsPath());
  saveAndReopen("near.json");
  EXPECT_NEAR((canvas->viewCenter() - first).norm(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(canvas->viewScale(), 5000);

  // Restored on a canvas that then shrinks so that the path leaves it: fitted again. (The paper
  // example's path is the line x = 49.6 cm; the view's centre is 7 cm right of it.)
  WorkspaceCanvas alone;
  alone.setScenario(paperExample());
  alone.resize(800, 800);
  alone.show();
  QApplication::processEvents();
  alone.restoreView(Vec2(0.496 + 0.07, 0), 5000);  // the path 350 px left of the centre
  ASSERT_TRUE(alone.showsPath());
  ASSERT_DOUBLE_EQ(alone.viewScale(), 5000);
  alone.resize(300, 300);
  QApplication::processEvents();
  EXPECT_TRUE(alone.showsPath());
  EXPECT_LT(alone.viewScale(), 5000);
}

// --- The window's geometry is restored inside the screen ---

TEST(WindowGeometry, AWindowLargerThanTheScreenIsFittedIntoIt) {
  EXPECT_EQ(fitIntoScreen(QRect(-100, 900, 1440, 900), QRect(0, 0, 1366, 768), 30),
            QRect(0, 30, 1366, 738));
  EXPECT_EQ(fitIntoScreen(QRect(1000, 500, 800, 600), QRect(0, 0, 1366, 768), 30),
            QRect(566, 168, 800, 600));
  EXPECT_EQ(fitIntoScreen(QRect(50, 60, 800, 600), QRect(0, 0, 1366, 768), 30),
            QRect(50, 60, 800, 600));
}

TEST(WindowGeometry, AfterTheWindowWasClosedMaximisedTheStatusBarWasBelowTheScreen) {
  const QRect available = QGuiApplication::primaryScreen()->availableGeometry();
  const QSize huge = available.size() + QSize(500, 400);
  QByteArray saved;
  {
    QMainWindow closed;
    closed.resize(huge);
    closed.showMaximized();
    QApplication::processEvents();
    ASSERT_TRUE(closed.isMaximized());
    saved = closed.saveGeometry();
  }
  QMainWindow next;
  next.resize(huge);
  restoreGeometryOnScreen(next, saved);
  EXPECT_TRUE(next.windowState() & Qt::WindowMaximized);
  EXPECT_TRUE(available.contains(next.normalGeometry())) << next.normalGeometry().width();
  next.show();
  QApplication::processEvents();
  EXPECT_TRUE(next.isMaximized());
  EXPECT_TRUE(available.contains(next.frameGeometry()));
  // Back to normal: the saved normal size was larger than the screen; it returns fitted (the
  // offscreen platform may shift it by its frame's few pixels: the size and the bottom count).
  next.showNormal();
  QApplication::processEvents();
  EXPECT_LE(next.width(), available.width());
  EXPECT_LE(next.geometry().bottom(), available.bottom());

  // No saved geometry (the first start) and a default size larger than the screen.
  QMainWindow first;
  first.resize(huge);
  restoreGeometryOnScreen(first, {});
  EXPECT_TRUE(available.contains(first.geometry()));
  EXPECT_GE(first.geometry().top(),
            available.top() + first.style()->pixelMetric(QStyle::PM_TitleBarHeight));
}

// --- Deviation mode's greyed n ---

TEST_F(WindowDefectsTest, InDeviationModeTheGreyedSegmentsShowedTheOldN) {
  Scenario s = paperExample();
  s.knots.mode = KnotSpec::Mode::Deviation;
  s.knots.toleranceCm = 0.05;
  s.knots.error = KnotSpec::ErrorKind::TimeSynchronous;
  const int found = knotsForAccuracy(s).n;
  ASSERT_NE(found, s.knots.segments);
  project()->edit(s, "deviation");
  settle();
  NumberField* n = window->parameters()->segmentsField();
  EXPECT_FALSE(n->isEnabled());
  EXPECT_EQ(n->spinBox()->text().trimmed(), QString::number(found));
  saveScreenshot(window->parameters(), "parameters-deviation-found-n.png");
  EXPECT_TRUE(
      window->parameters()->knotSearchLabel()->text().contains(QString("n = %1").arg(found)));
  // The scenario's stored n is untouched, and shown again in the segments mode.
  EXPECT_EQ(project()->scenario().knots.segments, 8);
  s.knots.mode = KnotSpec::Mode::Segments;
  project()->edit(s, "segments");
  settle();
  EXPECT_TRUE(n->isEnabled());
  EXPECT_EQ(n->spinBox()->text().trimmed(), "8");
}

TEST(NumberFieldBlank, ABlankFieldShowsNoNumberUntilTheNextValue) {
  NumberField field("n", 1, 100, 0, QString());
  field.setValue(8);
  field.setBlank();
  EXPECT_EQ(field.spinBox()->text().trimmed(), "");
  field.setValue(1);
  EXPECT_EQ(field.spinBox()->text().trimmed(), "1");
}

// --- The sweep panel ---

TEST_F(WindowDefectsTest, TheSweepPanelsCancelMovedWhenARunStarted) {
  ASSERT_TRUE(window->raiseDock("sweep"));
  QApplication::processEvents();
  SweepPanel* panel = window->sweep();
  const auto where = [panel](QWidget* w) { return QRect(w->mapTo(panel, QPoint()), w->size()); };
  const QRect run = where(panel->runButton()), cancel = where(panel->cancelButton());
  EXPECT_FALSE(panel->cancelButton()->isEnabled());
  EXPECT_TRUE(panel->cancelButton()->isVisible());
  // A run starts (the job says so, as it does when it starts one) and ends.
  emit panel->job()->busyChanged(true);
  QApplication::processEvents();
  EXPECT_TRUE(panel->cancelButton()->isEnabled());
  EXPECT_TRUE(panel->progressBar()->isVisible());
  EXPECT_EQ(where(panel->runButton()), run);
  EXPECT_EQ(where(panel->cancelButton()), cancel);
  saveScreenshot(panel, "sweep-running.png");
  emit panel->job()->busyChanged(false);
  QApplication::processEvents();
  EXPECT_FALSE(panel->cancelButton()->isEnabled());
  EXPECT_EQ(where(panel->cancelButton()), cancel);
}

TEST_F(WindowDefectsTest, IntegerKeysShowedDecimalsInTheSweepPanel) {
  SweepPanel* panel = window->sweep();
  QComboBox* key = panel->keyBox();
  const int segments = key->findText("knots.segments");
  ASSERT_GE(segments, 0);
  key->setCurrentIndex(segments);
  emit key->textActivated("knots.segments");
  EXPECT_EQ(panel->fromBox()->text(), "2");
  EXPECT_EQ(panel->toBox()->text(), "20");
  saveScreenshot(panel, "sweep-integer-key.png");
  // A real key shows its decimals again; a typed integer key (robot.elbow) none.
  key->setCurrentIndex(key->findText("planner.blend_ratio"));
  emit key->textActivated("planner.blend_ratio");
  EXPECT_EQ(panel->fromBox()->text(), "0.0500");
  key->setCurrentText("robot.elbow");
  EXPECT_EQ(panel->fromBox()->decimals(), 0);
  key->setCurrentText("robot.l1");
  EXPECT_EQ(panel->fromBox()->decimals(), 4);
  key->setCurrentText("knots.no_such_key");
  EXPECT_EQ(panel->fromBox()->decimals(), 4);
}

// --- Methods by their names in messages ---

TEST_F(WindowDefectsTest, MessagesMixedIdsWithTheNamesTheWindowShows) {
  pickMethod(Method::Block434);
  setSpin(window->parameters()->segmentsField(), 2);
  const QString error = window->planning()->error();
  EXPECT_EQ(error, "4-3-4… needs at least 3 knot segments, got 2");
  // Table 2's row of the method says the same.
  ComparisonTable* table = window->comparison();
  const QAbstractItemModel* model = table->view()->model();
  QStringList reasons;
  for (int row = 0; row < model->rowCount(); ++row)
    for (int column = 0; column < model->columnCount(); ++column)
      if (model->index(row, column).data().toString().contains("needs at least"))
        reasons << model->index(row, column).data().toString();
  const QString all = reasons.join("\n");
  EXPECT_TRUE(all.contains("cannot run here: 4-3-4… needs at least 3 knot segments, got 2"))
      << all.toStdString();
  EXPECT_FALSE(all.contains("method '")) << all.toStdString();
}

}  // namespace
}  // namespace trajlab
