#include "window_fixture.h"

#include <qcustomplot.h>

#include <QDropEvent>
#include <QMimeData>
#include <QScrollArea>
#include <QUrl>

#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"

namespace trajlab {

// --- Dialogs that answer without a person ---
void RecordingDialogs::error(QWidget*, const QString& title, const QString& text) {
  errors.push_back(title + "\n" + text);
}

Dialogs::SaveChoice RecordingDialogs::askSaveChanges(QWidget*, const QString&) {
  ++asked;
  return answer;
}

Dialogs::TourLeaveChoice RecordingDialogs::askLeaveTour(QWidget*) {
  ++tourAsked;
  return tourAnswer;
}

QString RecordingDialogs::openFileName(QWidget*, const QString&, const QString&,
                                       const QString& filter) {
  openFilter = filter;
  return openAnswer;
}

QString RecordingDialogs::saveFileName(QWidget*, const QString&, const QString& suggestion,
                                       const QString&) {
  saveSuggestions.push_back(suggestion);
  return saveAnswer;
}

// --- The window and small helpers ---
std::unique_ptr<MainWindow> makeWindow(RecordingDialogs** dialogs) {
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

QWidget* dockContent(const QDockWidget& dock) {
  const auto* scroll = qobject_cast<const QScrollArea*>(dock.widget());
  return scroll ? scroll->widget() : dock.widget();
}

QAction* menuAction(const QMainWindow& window, const QString& menu, const QString& text) {
  for (QAction* m : window.menuBar()->actions())
    if (m->menu() && m->text() == menu)
      for (QAction* a : m->menu()->actions())
        if (a->text() == text) return a;
  return nullptr;
}

void writeFile(const QString& name, const QByteArray& text) {
  QFile f(name);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write(text);
}

QByteArray readFile(const QString& name) {
  QFile f(name);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void mouse(QWidget* w, QEvent::Type type, QPointF at, Qt::MouseButton button,
           Qt::MouseButtons held) {
  QMouseEvent event(type, at, w->mapToGlobal(at), button, held, Qt::NoModifier);
  QApplication::sendEvent(w, &event);
}

// --- The fixture: drive the window as a user does ---
void WindowTest::SetUp() {
  window = makeWindow(&dialogs);
  settle();
}

void WindowTest::settle() {
  window->planning()->waitForIdle();
  QApplication::processEvents();
}

bool WindowTest::dropFile(const QString& file) {
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(file)});
  QDragEnterEvent enter(QPoint(200, 200), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(window.get(), &enter);
  if (!enter.isAccepted()) return false;
  QDropEvent drop(QPointF(200, 200), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(window.get(), &drop);
  settle();
  return drop.isAccepted();
}

void WindowTest::drawLine(const Vec2& a, const Vec2& b) {
  WorkspaceCanvas* canvas = window->canvas();
  canvas->setTool(WorkspaceCanvas::Tool::Line);
  const QPoint from = canvas->toScreen(a).toPoint(), to = canvas->toScreen(b).toPoint();
  QTest::mousePress(canvas, Qt::LeftButton, {}, from);
  QTest::mouseMove(canvas, to);
  QTest::mouseRelease(canvas, Qt::LeftButton, {}, to);
  settle();
}

void WindowTest::setSpin(NumberField* field, double v) {
  field->spinBox()->setValue(v);
  settle();
}

void WindowTest::pickMethod(Method m) {
  QComboBox* box = window->parameters()->methodBox();
  const int index = box->findData(static_cast<int>(m));
  box->setCurrentIndex(index);
  emit box->activated(index);
  settle();
}

// --- What the plots show against the core's samples ---
void WindowTest::expectPlotsMatchCore() {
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

}  // namespace trajlab
