// The Parameters dock with the deviation knot mode (knots.mode = "deviation"): the panel shows the
// mode, its fields and what the search found for the shown plan; editing the tolerance re-plans
// with the core's new n; switching modes is one undoable edit that keeps each mode's values.

#include <QLabel>

#include "pipeline/knots_for_accuracy.h"
#include "screenshot.h"
#include "window_fixture.h"

namespace trajlab {
namespace {

Scenario deviationExample(double toleranceCm) {
  Scenario s = paperExample();
  s.knots.mode = KnotSpec::Mode::Deviation;
  s.knots.toleranceCm = toleranceCm;
  s.knots.error = KnotSpec::ErrorKind::TimeSynchronous;
  return s;
}

class DeviationPanelTest : public WindowTest {
 protected:
  ParameterPanel* panel() { return window->parameters(); }
  KnotSpec::Mode shownMode() {
    return static_cast<KnotSpec::Mode>(panel()->knotModeBox()->currentData().toInt());
  }
  void pickKnotMode(KnotSpec::Mode mode) {
    QComboBox* box = panel()->knotModeBox();
    const int index = box->findData(static_cast<int>(mode));
    ASSERT_GE(index, 0);
    box->setCurrentIndex(index);
    emit box->activated(index);
    settle();
  }
};

TEST_F(DeviationPanelTest, ShowsTheModeTheToleranceAndTheResolvedN) {
  const Scenario scenario = deviationExample(0.05);
  const KnotSearch expected = knotsForAccuracy(scenario);
  project()->edit(scenario, "deviation");
  settle();
  ASSERT_TRUE(window->planning()->error().isEmpty()) << window->planning()->error().toStdString();

  EXPECT_EQ(shownMode(), KnotSpec::Mode::Deviation);
  EXPECT_EQ(panel()->knotModeBox()->currentText(), "for an accuracy (deviation)");
  EXPECT_DOUBLE_EQ(panel()->toleranceField()->value(), 0.05);
  EXPECT_EQ(panel()->errorKindBox()->currentData().toInt(),
            static_cast<int>(KnotSpec::ErrorKind::TimeSynchronous));
  EXPECT_TRUE(panel()->toleranceField()->isEnabled());
  EXPECT_TRUE(panel()->errorKindBox()->isEnabled());
  EXPECT_TRUE(panel()->sField()->isEnabled());  // deviation places its knots with s
  EXPECT_FALSE(panel()->segmentsField()->isEnabled());

  ASSERT_TRUE(shown().prepared.knotSearch.has_value());
  EXPECT_EQ(shown().prepared.knotSearch->n, expected.n);
  EXPECT_EQ(shown().prepared.knots.segments(), expected.n);
  const QString found = panel()->knotSearchLabel()->text();
  EXPECT_TRUE(found.contains(QString("n = %1").arg(expected.n))) << found.toStdString();
  EXPECT_TRUE(found.contains(QString("n − 1 = %1").arg(expected.n - 1))) << found.toStdString();
  const QString summary = panel()->pathInfoLabel()->text();
  EXPECT_TRUE(summary.contains(QString("%1 knots").arg(expected.n + 1))) << summary.toStdString();
  EXPECT_FALSE(summary.contains("9 knots")) << summary.toStdString();
  saveScreenshot(panel(), "parameters-deviation.png");
}

TEST_F(DeviationPanelTest, EditingTheToleranceReplansAndUndoRestores) {
  const Scenario scenario = deviationExample(0.05);
  const int before = knotsForAccuracy(scenario).n;
  const int after = knotsForAccuracy(deviationExample(0.2)).n;
  ASSERT_NE(before, after);
  project()->edit(scenario, "deviation");
  settle();
  const int steps = project()->undoStack()->count();

  setSpin(panel()->toleranceField(), 0.2);
  EXPECT_DOUBLE_EQ(project()->scenario().knots.toleranceCm, 0.2);
  EXPECT_EQ(project()->undoStack()->count(), steps + 1);
  ASSERT_TRUE(shown().prepared.knotSearch.has_value());
  EXPECT_EQ(shown().prepared.knotSearch->n, after);
  EXPECT_TRUE(panel()->knotSearchLabel()->text().contains(QString("n = %1").arg(after)));

  project()->undoStack()->undo();
  settle();
  EXPECT_DOUBLE_EQ(project()->scenario().knots.toleranceCm, 0.05);
  EXPECT_DOUBLE_EQ(panel()->toleranceField()->value(), 0.05);
  EXPECT_EQ(shown().prepared.knotSearch->n, before);
  EXPECT_TRUE(panel()->knotSearchLabel()->text().contains(QString("n = %1").arg(before)));
}

TEST_F(DeviationPanelTest, SwitchingModesIsUndoableAndKeepsEachModesValues) {
  Scenario scenario = deviationExample(0.05);
  scenario.knots.segments = 8;
  project()->edit(scenario, "deviation");
  settle();
  const int steps = project()->undoStack()->count();

  pickKnotMode(KnotSpec::Mode::Segments);
  EXPECT_EQ(project()->scenario().knots.mode, KnotSpec::Mode::Segments);
  EXPECT_EQ(project()->scenario().knots.segments, 8);  // the stored n, not the search's
  EXPECT_DOUBLE_EQ(project()->scenario().knots.toleranceCm, 0.05);  // kept for later
  EXPECT_EQ(project()->undoStack()->count(), steps + 1);
  EXPECT_EQ(shown().prepared.knots.segments(), 8);
  EXPECT_FALSE(panel()->toleranceField()->isEnabled());
  EXPECT_TRUE(panel()->segmentsField()->isEnabled());
  EXPECT_TRUE(panel()->pathInfoLabel()->text().contains("9 knots"));

  pickKnotMode(KnotSpec::Mode::Deviation);
  EXPECT_EQ(project()->scenario().knots.mode, KnotSpec::Mode::Deviation);
  EXPECT_DOUBLE_EQ(project()->scenario().knots.toleranceCm, 0.05);

  project()->undoStack()->undo();
  project()->undoStack()->undo();
  settle();
  EXPECT_EQ(project()->scenario().knots.mode, KnotSpec::Mode::Deviation);
  EXPECT_EQ(shownMode(), KnotSpec::Mode::Deviation);
}

TEST_F(DeviationPanelTest, ADeviationSpecIsNeverPredictedSmall) {
  // The search plans many segment counts: the estimate must not send it to the GUI thread.
  EXPECT_GE(plannedWork(deviationExample(0.05)) * 1e-4, Planning::kSyncBudgetMs);
}

}  // namespace
}  // namespace trajlab
