// The Sweep dock: a sweep of knots.s for two methods plots what core's sweep() gives, one graph
// per method; Cancel stops a sweep; the optimiser's Apply is one undoable edit; the scenario is
// never changed by a sweep. Screenshots go to $TRAJLAB_SCREENSHOT_DIR when it is set.

#include <qcustomplot.h>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <algorithm>
#include <cmath>

#include "plan/method.h"
#include "screenshot.h"
#include "shared/method_text.h"
#include "sweep/sweep_heat_map.h"
#include "sweep/sweep_job.h"
#include "sweep/sweep_panel.h"
#include "sweep/sweep_plot.h"
#include "tune/metric_path.h"
#include "window_fixture.h"

namespace trajlab {
namespace {

class SweepTest : public WindowTest {
 protected:
  SweepPanel* panel() { return window->sweep(); }
  void setUpSweep(const QString& key, double from, double to, int steps,
                  const std::vector<Method>& methods, const QString& metric) {
    panel()->keyBox()->setCurrentText(key);
    panel()->fromBox()->setValue(from);
    panel()->toBox()->setValue(to);
    panel()->stepsBox()->setValue(steps);
    panel()->checkMethods(methods);
    panel()->metricBox()->setCurrentText(metric);
  }
  void waitForSweep() {
    panel()->job()->waitForIdle();
    QApplication::processEvents();
  }
};

TEST_F(SweepTest, TheDockIsATabInTheViewMenu) {
  auto* dock = window->findChild<QDockWidget*>("sweep");
  ASSERT_NE(dock, nullptr);
  EXPECT_EQ(dockContent(*dock), panel());
  EXPECT_FALSE(window->tabifiedDockWidgets(dock).isEmpty());
  // Defaults: the scenario's own method and one more.
  const auto methods = panel()->checkedMethods();
  ASSERT_EQ(methods.size(), 2u);
  EXPECT_NE(std::find(methods.begin(), methods.end(), project()->scenario().planner.method),
            methods.end());
}

// Broke: before the first sweep the plot's axes were squeezed to a sliver at the left (an empty
// legend in QCustomPlot's layout grid takes the column's width); they fill the plot before a
// sweep, with a hint.
TEST(SweepPlot, BeforeAnySweepTheAxesFillThePlotAndSayWhatToDo) {
  SweepPlot plot;
  plot.resize(600, 360);
  plot.show();
  QApplication::processEvents();
  plot.plot()->replot();
  const QRect axes = plot.plot()->axisRect()->rect();
  EXPECT_GT(axes.width(), plot.plot()->width() * 3 / 4);
  ASSERT_EQ(plot.plot()->itemCount(), 1);
  auto* hint = qobject_cast<QCPItemText*>(plot.plot()->item(0));
  ASSERT_TRUE(hint);
  EXPECT_TRUE(hint->text().startsWith("No sweep yet"));
}

TEST_F(SweepTest, AFiveStepSweepOfSForTwoMethodsPlotsCoresRows) {
  const std::string metric = "max_path_error_cm";
  setUpSweep("knots.s", 1, 3, 5, {Method::LinearOverlapped, Method::Cubic},
             QString::fromStdString(metric));
  const std::vector<Method> methods = panel()->checkedMethods();  // in the list's order
  ASSERT_EQ(methods.size(), 2u);
  const Scenario before = project()->scenario();
  const int undoSteps = project()->undoStack()->count();
  QTest::mouseClick(panel()->runButton(), Qt::LeftButton);
  EXPECT_TRUE(panel()->cancelButton()->isEnabled());  // running in the worker
  waitForSweep();

  const SweepResult expected =
      sweep(before, project()->displayName().toStdString(), {"knots.s", 1, 3, 5, methods});
  QCustomPlot* plot = panel()->sweepPlot()->plot();
  ASSERT_EQ(plot->graphCount(), 2);
  for (int g = 0; g < 2; ++g) {
    const QCPGraph* graph = plot->graph(g);
    EXPECT_EQ(graph->name(), methodName(methods[g]));
    ASSERT_EQ(graph->data()->size(), 5);
    auto it = graph->data()->constBegin();
    for (int i = 0; i < 5; ++i, ++it) {
      EXPECT_DOUBLE_EQ(it->key, expected.values[i]);
      EXPECT_DOUBLE_EQ(it->value, metricValue(expected.methods[g].rows[i], metric))
          << "method " << g << " value " << i;
    }
  }
  EXPECT_TRUE(plot->legend->visible());
  EXPECT_TRUE(panel()->sweepPlot()->errors().isEmpty());
  EXPECT_FALSE(panel()->cancelButton()->isEnabled());
  // The scenario is never changed by a sweep.
  EXPECT_TRUE(project()->scenario() == before);
  EXPECT_EQ(project()->undoStack()->count(), undoSteps);

  // Another metric is plotted from the same rows.
  panel()->metricBox()->setCurrentText("joints.1.max_acc_deg_s2");
  EXPECT_DOUBLE_EQ(plot->graph(1)->data()->at(2)->value,
                   metricValue(expected.methods[1].rows[2], "joints.1.max_acc_deg_s2"));

  ASSERT_TRUE(window->raiseDock("sweep"));
  saveScreenshot(window.get(), "sweep-window.png");
  saveScreenshot(panel(), "sweep-dock.png");
}

// The second key: ticked, a sweep of s against n draws the chosen method's heat map of core's
// grid, its minimum the grid's; unticked, the form is as before.
TEST_F(SweepTest, ASecondKeyDrawsTheHeatMapOfCoresGrid) {
  setUpSweep("knots.s", 1, 3, 3, {Method::Cubic, Method::Lspb}, "max_path_error_cm");
  panel()->secondBox()->setChecked(true);
  panel()->key2Box()->setCurrentText("knots.segments");
  panel()->from2Box()->setValue(4);
  panel()->to2Box()->setValue(8);
  panel()->steps2Box()->setValue(3);
  panel()->mapMethodBox()->setCurrentIndex(
      panel()->mapMethodBox()->findData(static_cast<int>(Method::Lspb)));
  const Scenario before = project()->scenario();
  QTest::mouseClick(panel()->runButton(), Qt::LeftButton);
  waitForSweep();

  SweepSpec spec{"knots.s", 1, 3, 3, panel()->checkedMethods()};
  spec.second = SweepAxis{"knots.segments", 4, 8, 3};
  const SweepResult expected = sweep(before, project()->displayName().toStdString(), spec);
  ASSERT_EQ(panel()->heatMap()->panels().size(), 1u);
  const auto& shown = panel()->heatMap()->panels()[0];
  EXPECT_EQ(shown.method, Method::Lspb);
  const size_t m =
      std::find(spec.methods.begin(), spec.methods.end(), Method::Lspb) - spec.methods.begin();
  const auto minimum = sweepMinimum(expected, m, "max_path_error_cm");
  ASSERT_TRUE(minimum && shown.minimum);
  EXPECT_EQ(shown.minimum->i, minimum->i);
  EXPECT_EQ(shown.minimum->j, minimum->j);
  EXPECT_DOUBLE_EQ(shown.minimum->value, minimum->value);
  EXPECT_EQ(panel()->heatMap()->scaleLabel(), "max_path_error_cm [cm]");
  EXPECT_TRUE(project()->scenario() == before);

  ASSERT_TRUE(window->raiseDock("sweep"));
  saveScreenshot(window.get(), "sweep-heat-map-window.png");
}

TEST_F(SweepTest, AMethodThatCannotRunIsAGapAndListed) {
  // Block 4-3-4 needs at least 3 segments: n = 1, 2 are gaps.
  setUpSweep("knots.segments", 1, 5, 5, {Method::Block434}, "max_path_error_cm");
  QTest::mouseClick(panel()->runButton(), Qt::LeftButton);
  waitForSweep();
  QCustomPlot* plot = panel()->sweepPlot()->plot();
  ASSERT_EQ(plot->graphCount(), 1);
  ASSERT_EQ(plot->graph(0)->data()->size(), 5);
  EXPECT_TRUE(std::isnan(plot->graph(0)->data()->at(0)->value));
  EXPECT_FALSE(std::isnan(plot->graph(0)->data()->at(4)->value));
  ASSERT_FALSE(panel()->sweepPlot()->errors().isEmpty());
  EXPECT_TRUE(panel()->sweepPlot()->errors().front().contains("knots.segments = 1"))
      << panel()->sweepPlot()->errors().front().toStdString();
}

TEST_F(SweepTest, CancelStopsTheSweep) {
  // Its result is held, so that the sweep is under way at Cancel however fast the machine is
  // (it was a long sweep and a 100 ms wait).
  setUpSweep("knots.s", 1, 5, 5, {Method::Cubic, Method::Lspb}, "max_path_error_cm");
  panel()->job()->holdResults(true);
  QSignalSpy cancelled(panel()->job(), &SweepJob::cancelled);
  QTest::mouseClick(panel()->runButton(), Qt::LeftButton);
  ASSERT_TRUE(panel()->cancelButton()->isEnabled());
  QTest::mouseClick(panel()->cancelButton(), Qt::LeftButton);
  EXPECT_EQ(cancelled.count(), 1);
  EXPECT_FALSE(panel()->cancelButton()->isEnabled());
  EXPECT_TRUE(panel()->runButton()->isEnabled());
  panel()->job()->holdResults(false);
  waitForSweep();
  EXPECT_FALSE(panel()->lastSweep().has_value());  // the cancelled run delivers nothing
  EXPECT_EQ(panel()->sweepPlot()->plot()->graphCount(), 0);
  EXPECT_EQ(panel()->statusLabel()->text(), "Cancelled");
}

TEST_F(SweepTest, ApplyOfAnOptimumIsOneUndoableEdit) {
  setUpSweep("knots.s", 1, 5, 5, {Method::LinearOverlapped}, "max_path_error_cm");
  panel()->optimizeMethodBox()->setCurrentIndex(
      panel()->optimizeMethodBox()->findData(static_cast<int>(Method::LinearOverlapped)));
  const Scenario before = project()->scenario();
  QTest::mouseClick(panel()->optimizeButton(), Qt::LeftButton);
  waitForSweep();
  ASSERT_TRUE(panel()->lastOptimize().has_value()) << panel()->statusLabel()->text().toStdString();
  OptimizeSpec spec;
  spec.key = "knots.s";
  spec.from = 1;
  spec.to = 5;
  spec.method = Method::LinearOverlapped;
  const OptimizeResult expected = optimize(before, project()->displayName().toStdString(), spec);
  EXPECT_DOUBLE_EQ(panel()->lastOptimize()->bestValue, expected.bestValue);
  EXPECT_TRUE(project()->scenario() == before);  // optimising changes nothing
  ASSERT_TRUE(panel()->applyButton()->isEnabled());

  const int steps = project()->undoStack()->count();
  QTest::mouseClick(panel()->applyButton(), Qt::LeftButton);
  settle();
  EXPECT_DOUBLE_EQ(project()->scenario().knots.s, expected.bestValue);
  EXPECT_EQ(project()->undoStack()->count(), steps + 1);
  EXPECT_DOUBLE_EQ(shown().prepared.scenario.knots.s, expected.bestValue);
  project()->undoStack()->undo();
  settle();
  EXPECT_TRUE(project()->scenario() == before);
  EXPECT_DOUBLE_EQ(project()->scenario().knots.s, before.knots.s);
}

// Issue 21: the sweep plot marks the scenario's current value and, once optimised, the optimum
// (a line at the best value, a point at its objective); Apply moves the current value's line onto
// the optimum.
TEST_F(SweepTest, TheSweepPlotMarksTheCurrentValueAndTheOptimumTheyWereNotMarked) {
  const std::string metric = "max_path_error_cm";
  setUpSweep("knots.s", 1, 5, 5, {Method::LinearOverlapped, Method::Cubic},
             QString::fromStdString(metric));
  SweepPlot* plot = panel()->sweepPlot();
  QTest::mouseClick(panel()->runButton(), Qt::LeftButton);
  waitForSweep();
  ASSERT_NE(plot->currentLine(), nullptr);
  const double s = project()->scenario().knots.s;
  EXPECT_DOUBLE_EQ(plot->currentLine()->point1->coords().x(), s);
  EXPECT_DOUBLE_EQ(plot->currentLine()->point2->coords().x(), s);
  EXPECT_EQ(plot->optimumLine(), nullptr);  // not optimised yet

  panel()->optimizeMethodBox()->setCurrentIndex(
      panel()->optimizeMethodBox()->findData(static_cast<int>(Method::LinearOverlapped)));
  QTest::mouseClick(panel()->optimizeButton(), Qt::LeftButton);
  waitForSweep();
  ASSERT_TRUE(panel()->lastOptimize().has_value()) << panel()->statusLabel()->text().toStdString();
  const OptimizeResult& best = *panel()->lastOptimize();
  ASSERT_NE(plot->optimumLine(), nullptr);
  EXPECT_DOUBLE_EQ(plot->optimumLine()->point1->coords().x(), best.bestValue);
  EXPECT_DOUBLE_EQ(plot->optimumLine()->point2->coords().x(), best.bestValue);
  ASSERT_NE(plot->optimumPoint(), nullptr);  // the metric optimised is the one plotted
  EXPECT_DOUBLE_EQ(plot->optimumPoint()->position->coords().x(), best.bestValue);
  EXPECT_DOUBLE_EQ(plot->optimumPoint()->position->coords().y(), best.objective);

  // Another metric plotted: the optimum's line stays, its point (of another metric) goes.
  panel()->metricBox()->setCurrentText("joints.1.max_acc_deg_s2");
  ASSERT_NE(plot->optimumLine(), nullptr);
  EXPECT_EQ(plot->optimumPoint(), nullptr);
  panel()->metricBox()->setCurrentText(QString::fromStdString(metric));

  QTest::mouseClick(panel()->applyButton(), Qt::LeftButton);
  settle();
  ASSERT_NE(plot->currentLine(), nullptr);
  EXPECT_DOUBLE_EQ(plot->currentLine()->point1->coords().x(), best.bestValue);
  ASSERT_TRUE(window->raiseDock("sweep"));
  saveScreenshot(window.get(), "sweep-marks-window.png");
}

}  // namespace
}  // namespace trajlab
