// The TrajLab window driven like a user: mouse on the canvas, values in the panel, files.
// Every check compares what the GUI shows with what the core computes for the same scenario.

#include "window_fixture.h"

#include <qcustomplot.h>
#include <QSlider>

#include "plan/method.h"
#include "project/commands.h"

namespace trajlab {
namespace {

TEST_F(WindowTest, OpensOnThePaperExample) {
  EXPECT_TRUE(project()->scenario() == paperExample());
  EXPECT_TRUE(window->planning()->error().isEmpty());
  EXPECT_EQ(shown().prepared.knots.segments(), 8);
  EXPECT_FALSE(project()->isDirty());
  expectPlotsMatchCore();
}

TEST_F(WindowTest, DrawingALineGivesTheCoresKnots) {
  WorkspaceCanvas* canvas = window->canvas();
  canvas->setTool(WorkspaceCanvas::Tool::Line);
  const QPoint a = canvas->toScreen(Vec2(0.40, 0.25)).toPoint();
  const QPoint b = canvas->toScreen(Vec2(0.42, -0.20)).toPoint();
  QTest::mousePress(canvas, Qt::LeftButton, {}, a);
  QTest::mouseMove(canvas, b);
  QTest::mouseRelease(canvas, Qt::LeftButton, {}, b);
  settle();

  const Scenario& s = project()->scenario();
  const Vec2 wa = canvas->toWorld(a), wb = canvas->toWorld(b);
  ASSERT_EQ(s.path.type, PathSpec::Type::Polyline);
  ASSERT_EQ(s.path.points.size(), 2u);
  EXPECT_EQ(s.path.points[0], wa);
  EXPECT_EQ(s.path.points[1], wb);
  const KnotSet expected =
      buildKnots(Path::polyline({wa, wb}), s.knots, s.timing, Scara(s.robot.params()));
  const KnotSet& knots = shown().prepared.knots;
  ASSERT_EQ(knots.point.size(), 9u);
  for (size_t k = 0; k < knots.point.size(); ++k) {
    EXPECT_EQ(knots.point[k], expected.point[k]) << "knot " << k;
    EXPECT_EQ(knots.time[k], expected.time[k]) << "knot " << k;
  }
  EXPECT_LT(knots.segmentLength(0), knots.segmentLength(1));  // s = 2.97: shorter end segments
  EXPECT_EQ(project()->undoStack()->count(), 1);
  expectPlotsMatchCore();
}

TEST_F(WindowTest, DrawingAPolylineEndsOnDoubleClick) {
  WorkspaceCanvas* canvas = window->canvas();
  canvas->setTool(WorkspaceCanvas::Tool::Polyline);
  const QPoint p[3] = {canvas->toScreen(Vec2(0.45, 0.2)).toPoint(),
                       canvas->toScreen(Vec2(0.30, 0.0)).toPoint(),
                       canvas->toScreen(Vec2(0.45, -0.2)).toPoint()};
  QTest::mouseClick(canvas, Qt::LeftButton, {}, p[0]);
  QTest::mouseClick(canvas, Qt::LeftButton, {}, p[1]);
  QTest::mouseClick(canvas, Qt::LeftButton, {}, p[2]);
  QTest::mouseDClick(canvas, Qt::LeftButton, {}, p[2]);
  settle();
  const Scenario& s = project()->scenario();
  ASSERT_EQ(s.path.points.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(s.path.points[i], canvas->toWorld(p[i]));
}

TEST_F(WindowTest, AnUnreachablePointIsRefusedWithTheReason) {
  WorkspaceCanvas* canvas = window->canvas();
  canvas->setTool(WorkspaceCanvas::Tool::Line);
  QSignalSpy messages(canvas, &WorkspaceCanvas::message);
  const QPoint base = canvas->toScreen(Vec2(0.01, 0.0)).toPoint();  // inside the inner radius
  QTest::mousePress(canvas, Qt::LeftButton, {}, base);
  QTest::mouseRelease(canvas, Qt::LeftButton, {}, canvas->toScreen(Vec2(0.4, 0.0)).toPoint());
  settle();
  ASSERT_GE(messages.count(), 1);
  EXPECT_FALSE(messages.first().first().toString().isEmpty());
  EXPECT_TRUE(project()->scenario() == paperExample());
  EXPECT_EQ(project()->undoStack()->count(), 0);
}

TEST_F(WindowTest, DraggingAKnotMovesItAndUndoRestores) {
  WorkspaceCanvas* canvas = window->canvas();
  const std::vector<Vec2> before = shown().prepared.knots.point;
  const QPointF from = canvas->toScreen(before[4]);
  const QPointF to = from + QPointF(-40, 10);
  mouse(canvas, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
  mouse(canvas, QEvent::MouseMove, from + QPointF(-20, 5), Qt::NoButton, Qt::LeftButton);
  mouse(canvas, QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton);
  mouse(canvas, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
  settle();

  const Scenario& s = project()->scenario();
  EXPECT_EQ(s.knots.mode, KnotSpec::Mode::Vertices);
  ASSERT_EQ(s.path.points.size(), 9u);
  const std::vector<Vec2>& after = shown().prepared.knots.point;
  ASSERT_EQ(after.size(), 9u);
  for (size_t k = 0; k < after.size(); ++k) {
    const Vec2 expected = k == 4 ? canvas->toWorld(to) : before[k];
    EXPECT_LT((after[k] - expected).norm(), 1e-12) << "knot " << k;
  }
  EXPECT_EQ(project()->undoStack()->count(), 1);  // one drag, one undo step
  EXPECT_TRUE(project()->isDirty());

  project()->undoStack()->undo();
  settle();
  EXPECT_TRUE(project()->scenario() == paperExample());
  EXPECT_EQ(shown().prepared.knots.point, before);
  EXPECT_FALSE(project()->isDirty());
}

// Broke in CI: under load a drag's two moves came more than the merge window apart and became two
// undo steps. A gesture is one step however long it takes; the next gesture is another.
TEST_F(WindowTest, ADragSlowerThanTheMergeWindowIsOneUndoStep) {
  WorkspaceCanvas* canvas = window->canvas();
  const std::vector<Vec2> before = shown().prepared.knots.point;
  const QPointF from = canvas->toScreen(before[4]);
  mouse(canvas, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
  mouse(canvas, QEvent::MouseMove, from + QPointF(-20, 5), Qt::NoButton, Qt::LeftButton);
  QTest::qWait(ScenarioEditCommand::kMergeWindowMs + 200);
  mouse(canvas, QEvent::MouseMove, from + QPointF(-40, 10), Qt::NoButton, Qt::LeftButton);
  mouse(canvas, QEvent::MouseButtonRelease, from + QPointF(-40, 10), Qt::LeftButton, Qt::NoButton);
  settle();
  EXPECT_EQ(project()->undoStack()->count(), 1);
  // A second drag of the same knot, at once: a second step.
  const QPointF again = canvas->toScreen(shown().prepared.knots.point[4]);
  mouse(canvas, QEvent::MouseButtonPress, again, Qt::LeftButton, Qt::LeftButton);
  mouse(canvas, QEvent::MouseMove, again + QPointF(10, 10), Qt::NoButton, Qt::LeftButton);
  mouse(canvas, QEvent::MouseButtonRelease, again + QPointF(10, 10), Qt::LeftButton, Qt::NoButton);
  settle();
  EXPECT_EQ(project()->undoStack()->count(), 2);
  project()->undoStack()->undo();
  project()->undoStack()->undo();
  settle();
  EXPECT_TRUE(project()->scenario() == paperExample());
}

// The same for a held slider; a value typed after the merge window is a step of its own. (That
// typed values within the window merge is not checked here: how long a re-plan takes between
// two of them depends on the machine's load; CI saw more than 1.5 s.)
TEST_F(WindowTest, AHeldSliderIsOneUndoStepAndTypingAfterTheWindowIsAnother) {
  QSlider* slider = window->parameters()->sField()->slider();
  slider->setSliderDown(true);  // emits sliderPressed, as a mouse press on the handle does
  slider->setValue(slider->value() + 50);
  QTest::qWait(ScenarioEditCommand::kMergeWindowMs + 200);
  slider->setValue(slider->value() + 50);
  slider->setSliderDown(false);
  settle();
  EXPECT_EQ(project()->undoStack()->count(), 1);
  slider->setSliderDown(true);
  slider->setValue(slider->value() + 50);
  slider->setSliderDown(false);
  settle();
  EXPECT_EQ(project()->undoStack()->count(), 2);
  // Typed: a step of its own (not the slider's gesture), and after the window another.
  setSpin(window->parameters()->sField(), 2.0);
  EXPECT_EQ(project()->undoStack()->count(), 3);
  QTest::qWait(ScenarioEditCommand::kMergeWindowMs + 200);
  setSpin(window->parameters()->sField(), 3.0);
  EXPECT_EQ(project()->undoStack()->count(), 4);
  EXPECT_EQ(project()->scenario().knots.s, 3.0);
}

TEST_F(WindowTest, ChangingSMethodAndBlendRatioReplotsTheCoresOutput) {
  ParameterPanel* panel = window->parameters();
  setSpin(panel->sField(), 2.0);
  EXPECT_EQ(project()->scenario().knots.s, 2.0);
  expectPlotsMatchCore();

  pickMethod(Method::Lspb);
  EXPECT_EQ(project()->scenario().planner.method, Method::Lspb);
  expectPlotsMatchCore();

  setSpin(panel->blendField(), 0.4);
  EXPECT_DOUBLE_EQ(project()->scenario().planner.blendRatio, 0.4);
  expectPlotsMatchCore();
  EXPECT_EQ(project()->undoStack()->count(), 3);

  project()->undoStack()->undo();
  settle();
  EXPECT_DOUBLE_EQ(project()->scenario().planner.blendRatio, 0.25);
  expectPlotsMatchCore();
}

TEST_F(WindowTest, AnInvalidCombinationIsExplainedAndKeepsTheLastResult) {
  pickMethod(Method::Block434);
  ASSERT_TRUE(window->planning()->error().isEmpty());
  setSpin(window->parameters()->segmentsField(), 2);
  EXPECT_EQ(project()->scenario().knots.segments, 2);
  EXPECT_TRUE(window->planning()->error().contains("needs at least"))
      << window->planning()->error().toStdString();
  EXPECT_FALSE(window->parameters()->segmentsField()->message().isEmpty());
  EXPECT_EQ(shown().prepared.knots.segments(), 8);  // the last valid result stays
  EXPECT_EQ(shown().main.settings.method, Method::Block434);
}

TEST_F(WindowTest, SaveAndOpenRoundTrip) {
  setSpin(window->parameters()->sField(), 2.5);
  window->canvas()->setErrorGain(25);
  const QString file = dir.filePath("project.json");
  ASSERT_TRUE(window->saveTo(file));
  EXPECT_FALSE(project()->isDirty());
  EXPECT_EQ(project()->fileName(), QFileInfo(file).absoluteFilePath());

  RecordingDialogs* otherDialogs = nullptr;
  auto other = makeWindow(&otherDialogs);
  ASSERT_TRUE(other->openFile(file));
  EXPECT_TRUE(otherDialogs->errors.empty());
  EXPECT_TRUE(other->project()->scenario() == project()->scenario());
  EXPECT_EQ(other->project()->scenario().knots.s, 2.5);
  EXPECT_EQ(other->canvas()->errorGain(), 25);
  // Saving what was opened writes the same file again.
  const QString again = dir.filePath("again.json");
  ASSERT_TRUE(other->saveTo(again));
  EXPECT_EQ(readFile(again), readFile(file));
}

TEST_F(WindowTest, DroppingAFileOpensIt) {
  const QString file = dir.filePath("dropped.json");
  Scenario s = paperExample();
  s.knots.segments = 6;
  project()->edit(s, "n = 6");
  ASSERT_TRUE(window->saveTo(file));
  project()->reset(paperExample());

  EXPECT_TRUE(dropFile(file));
  EXPECT_TRUE(dialogs->errors.empty()) << dialogs->errors.front().toStdString();
  EXPECT_EQ(project()->fileName(), QFileInfo(file).absoluteFilePath());
  EXPECT_EQ(project()->scenario().knots.segments, 6);
  EXPECT_EQ(shown().prepared.knots.segments(), 6);
}

TEST_F(WindowTest, TheTimelineStepsFromKnotToKnot) {
  Timeline* timeline = window->timeline();
  const auto& times = shown().prepared.knots.time;
  timeline->setTime(0);
  timeline->stepKnot(+1);
  EXPECT_DOUBLE_EQ(timeline->time(), times[1]);
  timeline->stepKnot(+1);
  EXPECT_DOUBLE_EQ(timeline->time(), times[2]);
  timeline->stepKnot(-1);
  EXPECT_DOUBLE_EQ(timeline->time(), times[1]);
  timeline->setTime(1e9);
  EXPECT_DOUBLE_EQ(timeline->time(), times.back());
}

TEST_F(WindowTest, ABadFileGivesAnErrorAndLeavesTheProjectUntouched) {
  setSpin(window->parameters()->sField(), 2.5);
  const Scenario before = project()->scenario();
  const int steps = project()->undoStack()->count();
  for (const QByteArray& text :
       {QByteArray("{ not json"),
        QByteArray(R"({"trajlab": 1, "path": {"type": "polyline", "points": [[0.4, 0.1]]},
                                               "knots": {"segments": 0}})")}) {
    const QString bad = dir.filePath("bad.json");
    writeFile(bad, text);
    dialogs->errors.clear();
    EXPECT_FALSE(window->openFile(bad));
    ASSERT_EQ(dialogs->errors.size(), 1u);
    EXPECT_TRUE(dialogs->errors[0].contains("bad.json")) << dialogs->errors[0].toStdString();
    EXPECT_TRUE(project()->scenario() == before);
    EXPECT_TRUE(project()->isDirty());
    EXPECT_TRUE(project()->fileName().isEmpty());
    EXPECT_EQ(project()->undoStack()->count(), steps);
  }
  EXPECT_EQ(dialogs->asked, 2);  // asked to save the unsaved edit first, answered "discard"
}

TEST_F(WindowTest, TheRealErrorDialogAppears) {
  auto plain = std::make_unique<MainWindow>(
      MainWindow::Options{.useSettings = false, .simulateTableAlways = false});
  plain->show();
  const QString bad = dir.filePath("broken.json");
  writeFile(bad, "[1, 2");
  QString seen;
  QTimer closer;
  QObject::connect(&closer, &QTimer::timeout, [&] {
    if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
      seen = box->windowTitle() + "\n" + box->text();
      box->accept();
    }
  });
  closer.start(20);
  EXPECT_FALSE(plain->openFile(bad));
  EXPECT_TRUE(seen.contains("broken.json")) << seen.toStdString();
  EXPECT_TRUE(plain->project()->scenario() == paperExample());
}

TEST_F(WindowTest, CancelAtTheUnsavedPromptKeepsTheProject) {
  setSpin(window->parameters()->sField(), 3.5);
  const Scenario edited = project()->scenario();
  dialogs->answer = Dialogs::SaveChoice::Cancel;
  window->newProject();
  EXPECT_TRUE(project()->scenario() == edited);
  EXPECT_TRUE(project()->isDirty());
  dialogs->answer = Dialogs::SaveChoice::Discard;
  window->newProject();
  EXPECT_TRUE(project()->scenario() == paperExample());
  EXPECT_FALSE(project()->isDirty());
}

TEST_F(WindowTest, PlotsExportAsPngPdfAndSvg) {
  for (const char* name : {"plots.png", "plots.pdf", "plots.svg"}) {
    const QString file = dir.filePath(name);
    window->plots()->exportTo(file);
    EXPECT_GT(QFileInfo(file).size(), 1000) << name;
  }
  EXPECT_THROW(window->plots()->exportTo(dir.filePath("plots.txt")), Error);
}

TEST_F(WindowTest, ThePlansShownAreSimulatedInTheBackgroundOneSampleEach) {
  ViewState state = window->viewState();
  state.overlay = {Method::Lspb};
  window->applyViewState(state);
  settle();
  const PlanSet& plans = shown();
  const auto simulation = window->planning()->simulation();
  ASSERT_TRUE(simulation);
  EXPECT_EQ(simulation->plans.get(), &plans);
  EXPECT_TRUE(simulation->error.isEmpty()) << simulation->error.toStdString();
  ASSERT_TRUE(simulation->main);
  EXPECT_EQ(simulation->main->samples.size(), plans.main.samples.size());
  ASSERT_EQ(plans.overlays.size(), 1u);
  ASSERT_EQ(simulation->overlays.size(), 1u);
  ASSERT_TRUE(simulation->overlays[0]);
  EXPECT_EQ(simulation->overlays[0]->samples.size(), plans.overlays[0].result->samples.size());
  // The plots show the current method's simulated θ, θ̇ and its tracking error.
  const auto& tracked = simulation->main->samples;
  for (int j = 0; j < 2; ++j) {
    for (PlotPanel::Row row : {PlotPanel::Position, PlotPanel::Velocity, PlotPanel::PathError}) {
      const QCPGraph* g = window->plots()->simulatedGraph(row, j);
      ASSERT_NE(g, nullptr);
      ASSERT_EQ(g->data()->size(), static_cast<int>(tracked.size()));
    }
    const QCPGraph* error = window->plots()->simulatedGraph(PlotPanel::PathError, j);
    const size_t k = tracked.size() / 2;
    EXPECT_NEAR((error->data()->constBegin() + k)->value,
                radToDeg(std::abs(tracked[k].q[j] - plans.main.samples[k].q[j])), 1e-9);
  }
  // The overlaid method's tracking error is drawn beside it (it was not: the methods' tracking
  // could not be compared), θ1 then θ2, in the method's colour.
  const auto& overlaid = window->plots()->simulatedOverlayGraphs();
  ASSERT_EQ(overlaid.size(), 2u);
  const auto& lspb = simulation->overlays[0]->samples;
  const size_t k = lspb.size() / 3;
  for (int j = 0; j < 2; ++j)
    EXPECT_NEAR((overlaid[j]->data()->constBegin() + k)->value,
                radToDeg(std::abs(lspb[k].q[j] - plans.overlays[0].result->samples[k].q[j])), 1e-9);
  EXPECT_EQ(overlaid[0]->pen().color(), methodColor(Method::Lspb).lighter(140));
}

}  // namespace
}  // namespace trajlab
