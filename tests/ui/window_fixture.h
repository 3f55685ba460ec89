#pragma once
// The window tests' fixture: a MainWindow whose dialogs answer without a person, and helpers that
// drive it like a user and compare what it shows with what the core computes.

#include <gtest/gtest.h>
#include <qcustomplot.h>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include "canvas/workspace_canvas.h"
#include "support/hang_deadline.h"
#include "common/error.h"
#include "knots/knot_set.h"
#include "parameters/number_field.h"
#include "parameters/parameter_panel.h"
#include "path/path.h"
#include "plots/plot_panel.h"
#include "project/planning.h"
#include "project/project.h"
#include "shared/palette.h"
#include "timeline/timeline.h"
#include "window/dialogs.h"
#include "window/main_window.h"

namespace trajlab {

// Answers every question without a person and records the error messages.
struct RecordingDialogs : Dialogs {
  std::vector<QString> errors;
  SaveChoice answer = SaveChoice::Discard;
  int asked = 0;
  void error(QWidget*, const QString& title, const QString& text) override {
    errors.push_back(title + "\n" + text);
  }
  SaveChoice askSaveChanges(QWidget*, const QString&) override {
    ++asked;
    return answer;
  }
  TourLeaveChoice tourAnswer = TourLeaveChoice::Restore;
  int tourAsked = 0;
  TourLeaveChoice askLeaveTour(QWidget*) override {
    ++tourAsked;
    return tourAnswer;
  }
  QString openFileName(QWidget*, const QString&, const QString&, const QString&) override {
    return {};
  }
  QString saveFileName(QWidget*, const QString&, const QString& suggestion,
                       const QString&) override {
    saveSuggestions.push_back(suggestion);
    return saveAnswer;
  }
  std::vector<QString> saveSuggestions;
  QString saveAnswer;  // the file every save dialog answers with (empty: cancelled)
};

// The tests' window: no settings, and Table 2's tracked values simulated only while it shows them
// (most tests need the plans only; simulating all 15 methods was most of every settle()).
inline std::unique_ptr<MainWindow> makeWindow(RecordingDialogs** dialogs) {
  auto window = std::make_unique<MainWindow>(
      MainWindow::Options{.useSettings = false, .simulateTableAlways = false});
  auto recording = std::make_unique<RecordingDialogs>();
  if (dialogs) *dialogs = recording.get();
  window->setDialogs(std::move(recording));
  window->resize(1400, 900);
  window->show();
  QApplication::processEvents();
  return window;
}

// The action `text` of the menu `menu` ("&View", "&Help") of `window`; null when there is none.
inline QAction* menuAction(const QMainWindow& window, const QString& menu, const QString& text) {
  for (QAction* m : window.menuBar()->actions())
    if (m->menu() && m->text() == menu)
      for (QAction* a : m->menu()->actions())
        if (a->text() == text) return a;
  return nullptr;
}

inline void writeFile(const QString& name, const QByteArray& text) {
  QFile f(name);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write(text);
}

inline QByteArray readFile(const QString& name) {
  QFile f(name);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// A mouse event with the buttons held, as a drag sends them.
inline void mouse(QWidget* w, QEvent::Type type, QPointF at, Qt::MouseButton button,
                  Qt::MouseButtons held) {
  QMouseEvent event(type, at, w->mapToGlobal(at), button, held, Qt::NoModifier);
  QApplication::sendEvent(w, &event);
}

class WindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window = makeWindow(&dialogs);
    settle();
  }
  void settle() {
    window->planning()->waitForIdle();
    QApplication::processEvents();
  }
  Project* project() { return window->project(); }
  const PlanSet& shown() { return *window->planning()->current(); }
  // Draws a line from a to b [m] with the line tool, as a mouse does, and lets it plan.
  void drawLine(const Vec2& a, const Vec2& b) {
    WorkspaceCanvas* canvas = window->canvas();
    canvas->setTool(WorkspaceCanvas::Tool::Line);
    const QPoint from = canvas->toScreen(a).toPoint(), to = canvas->toScreen(b).toPoint();
    QTest::mousePress(canvas, Qt::LeftButton, {}, from);
    QTest::mouseMove(canvas, to);
    QTest::mouseRelease(canvas, Qt::LeftButton, {}, to);
    settle();
  }
  void setSpin(NumberField* field, double v) {
    field->spinBox()->setValue(v);
    settle();
  }
  void pickMethod(Method m) {
    QComboBox* box = window->parameters()->methodBox();
    const int index = box->findData(static_cast<int>(m));
    box->setCurrentIndex(index);
    emit box->activated(index);
    settle();
  }

  // Every curve of the current method equals the core's samples of the same scenario, in display
  // units.
  void expectPlotsMatchCore() {
    const PreparedScenario prepared = prepare(project()->scenario());
    const PlanResult expected = planMethod(prepared);
    const Method m = project()->scenario().planner.method;
    for (int j = 0; j < 2; ++j) {
      const QCPGraph* rows[3] = {window->plots()->graph(PlotPanel::Position, m, j),
                                 window->plots()->graph(PlotPanel::Velocity, m, j),
                                 window->plots()->graph(PlotPanel::Acceleration, m, j)};
      for (int r = 0; r < 3; ++r) {
        ASSERT_NE(rows[r], nullptr);
        ASSERT_EQ(rows[r]->data()->size(), static_cast<int>(expected.samples.size()));
        auto it = rows[r]->data()->constBegin();
        for (const Sample& s : expected.samples) {
          const double value = r == 0 ? s.q[j] : (r == 1 ? s.dq[j] : s.ddq[j]);
          ASSERT_DOUBLE_EQ(it->key, s.t);
          ASSERT_DOUBLE_EQ(it->value, radToDeg(value))
              << "row " << r << " joint " << j << " t " << s.t;
          ++it;
        }
      }
    }
    const QCPGraph* cartesian =
        window->plots()->graph(PlotPanel::PathError, m, PlotPanel::kCartesian);
    ASSERT_NE(cartesian, nullptr);
    auto it = cartesian->data()->constBegin();
    for (const Sample& s : expected.samples)
      ASSERT_DOUBLE_EQ((it++)->value, (s.tool - s.desired).norm() * 100);
    ASSERT_EQ(shown().prepared.knots.point.size(),
              expected.samples.empty() ? 0 : prepared.knots.point.size());
  }

  std::unique_ptr<MainWindow> window;
  RecordingDialogs* dialogs = nullptr;
  QTemporaryDir dir;
};

}  // namespace trajlab
