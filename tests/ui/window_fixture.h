#pragma once
// The window tests' fixture: a MainWindow whose dialogs answer without a person, and helpers that
// drive it like a user and compare what it shows with what the core computes. The helpers are
// compiled once (window_fixture.cpp); a test includes the headers of what it uses itself.

#include <gtest/gtest.h>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFile>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>
#include <memory>
#include <vector>

#include "canvas/workspace_canvas.h"
#include "common/error.h"
#include "knots/knot_set.h"
#include "parameters/number_field.h"
#include "parameters/parameter_panel.h"
#include "path/path.h"
#include "plan/method_id.h"
#include "plots/plot_panel.h"
#include "project/planning.h"
#include "project/project.h"
#include "shared/palette.h"
#include "support/hang_deadline.h"
#include "timeline/timeline.h"
#include "window/dialogs.h"
#include "window/main_window.h"

namespace trajlab {

// Answers every question without a person and records the error messages.
struct RecordingDialogs : Dialogs {
  std::vector<QString> errors;
  SaveChoice answer = SaveChoice::Discard;
  int asked = 0;
  void error(QWidget*, const QString& title, const QString& text) override;
  SaveChoice askSaveChanges(QWidget*, const QString&) override;
  TourLeaveChoice tourAnswer = TourLeaveChoice::Restore;
  int tourAsked = 0;
  TourLeaveChoice askLeaveTour(QWidget*) override;
  QString openFileName(QWidget*, const QString&, const QString&, const QString& filter) override;
  QString openAnswer;  // the file every open dialog answers with (empty: cancelled)
  QString openFilter;  // the filter the last open dialog offered
  QString saveFileName(QWidget*, const QString&, const QString& suggestion,
                       const QString&) override;
  std::vector<QString> saveSuggestions;
  QString saveAnswer;  // the file every save dialog answers with (empty: cancelled)
};

// The tests' window: no settings, and Table 2's tracked values simulated only while it shows them
// (most tests need the plans only; simulating all 15 methods was most of every settle()).
std::unique_ptr<MainWindow> makeWindow(RecordingDialogs** dialogs);

// What a dock shows: its widget, or the widget its scroll area holds (panels scroll in the window).
QWidget* dockContent(const QDockWidget& dock);

// The action `text` of the menu `menu` ("&View", "&Help") of `window`; null when there is none.
QAction* menuAction(const QMainWindow& window, const QString& menu, const QString& text);

void writeFile(const QString& name, const QByteArray& text);
QByteArray readFile(const QString& name);

// A mouse event with the buttons held, as a drag sends them.
void mouse(QWidget* w, QEvent::Type type, QPointF at, Qt::MouseButton button,
           Qt::MouseButtons held);

class WindowTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void settle();
  Project* project() { return window->project(); }
  const PlanSet& shown() { return *window->planning()->current(); }
  // Draws a line from a to b [m] with the line tool, as a mouse does, and lets it plan.
  void drawLine(const Vec2& a, const Vec2& b);
  void setSpin(NumberField* field, double v);
  void pickMethod(Method m);
  // Drags `file` onto the window and drops it, as a file manager does, and lets it plan; whether
  // the window took the drag and the drop.
  bool dropFile(const QString& file);
  // Every curve of the current method equals the core's samples of the same scenario, in display
  // units.
  void expectPlotsMatchCore();

  std::unique_ptr<MainWindow> window;
  RecordingDialogs* dialogs = nullptr;
  QTemporaryDir dir;
};

}  // namespace trajlab
