// The guided tour (Help ▸ Guided tour of the paper example): each step applies exactly its
// method and s as one undoable edit, Back returns to the previous step's state, the step's view
// is raised, and leaving returns to the user's scenario (or keeps the tour's) without losing it.
// Screenshots go to $TRAJLAB_SCREENSHOT_DIR when it is set.

#include <QPushButton>

#include "explain/explanation_view.h"
#include "plan/method.h"
#include "screenshot.h"
#include "shared/method_text.h"
#include "teach/guided_tour.h"
#include "tour/tour_panel.h"
#include "window_fixture.h"

namespace trajlab {
namespace {

class TourTest : public WindowTest {
 protected:
  TourPanel* tour() { return window->tour(); }
  void expectStep(int k) {
    const TourStep& step = guidedTour()[static_cast<size_t>(k)];
    SCOPED_TRACE(step.title);
    EXPECT_EQ(tour()->step(), k);
    const Scenario& s = project()->scenario();
    EXPECT_EQ(s.planner.method, step.method);
    EXPECT_EQ(s.knots.s, step.s);
    EXPECT_EQ(s.knots.segments, step.segments);
    EXPECT_EQ(s.knots.mode, KnotSpec::Mode::Segments);
    // The window plans what the step sets, and the panel says it, naming the method.
    EXPECT_EQ(shown().main.settings.method, step.method);
    const QString text = tour()->text();
    EXPECT_TRUE(text.contains(QString::fromStdString(step.title)));
    EXPECT_TRUE(text.contains(methodName(step.method))) << text.toStdString();
  }
  QPushButton* button(const QString& text) {
    for (QPushButton* b : tour()->findChildren<QPushButton*>())
      if (b->text() == text) return b;
    return nullptr;
  }
};

TEST_F(TourTest, StartsFromTheHelpMenuOnThePaperExample) {
  QAction* start = menuAction(*window, "&Help", "&Guided tour of the paper example");
  ASSERT_NE(start, nullptr);
  start->trigger();
  settle();
  EXPECT_TRUE(tour()->isVisible());
  EXPECT_TRUE(tour()->active());
  EXPECT_EQ(project()->scenario().name, tourStartScenario().name);
  expectStep(0);
}

TEST_F(TourTest, ForwardAndBackApplyEachStepExactly) {
  const int before = project()->undoStack()->count();
  window->startTour();
  settle();
  const int n = tour()->stepCount();
  ASSERT_EQ(n, static_cast<int>(guidedTour().size()));
  std::vector<Scenario> states{project()->scenario()};
  expectStep(0);
  for (int k = 1; k < n; ++k) {
    button("Next ▶")->click();
    settle();
    expectStep(k);
    states.push_back(project()->scenario());
  }
  EXPECT_FALSE(button("Next ▶")->isEnabled());
  // One undo step per step.
  EXPECT_EQ(project()->undoStack()->count(), before + n);
  for (int k = n - 2; k >= 0; --k) {
    button("◀ Back")->click();
    settle();
    expectStep(k);
    EXPECT_TRUE(project()->scenario() == states[static_cast<size_t>(k)]) << "step " << k;
  }
  EXPECT_FALSE(button("◀ Back")->isEnabled());
  // Undo takes a step's settings back as any edit: to the last step's state, before Back.
  project()->undoStack()->undo();
  EXPECT_TRUE(project()->scenario() == states[1]);
}

TEST_F(TourTest, RaisesTheViewOfEachStep) {
  window->startTour();
  settle();
  for (int k = 0; k < tour()->stepCount(); ++k) {
    if (k > 0) tour()->next();
    settle();
    const TourView view = guidedTour()[static_cast<size_t>(k)].view;
    if (view == TourView::Explain) {
      EXPECT_TRUE(window->explanation()->isVisible()) << "step " << k + 1;
    }
    if (view == TourView::Plots) {
      EXPECT_TRUE(window->plots()->isVisible()) << "step " << k + 1;
    }
  }
  EXPECT_TRUE(tour()->isVisible());  // the tour itself stays in view
}

TEST_F(TourTest, LeavingReturnsToTheUsersUnsavedWork) {
  // The user's unsaved edit.
  Scenario mine = project()->scenario();
  mine.timing.speed = 0.12;
  mine.planner.method = Method::Lspb;
  project()->edit(mine, "my speed");
  settle();
  const int index = project()->undoStack()->index();
  ASSERT_TRUE(project()->isDirty());

  window->startTour();
  settle();
  tour()->next();
  tour()->next();
  settle();
  EXPECT_FALSE(project()->scenario() == mine);

  // Cancel stays in the tour.
  dialogs->tourAnswer = Dialogs::TourLeaveChoice::Cancel;
  button("Leave tour")->click();
  EXPECT_EQ(dialogs->tourAsked, 1);
  EXPECT_TRUE(tour()->active());

  dialogs->tourAnswer = Dialogs::TourLeaveChoice::Restore;
  button("Leave tour")->click();
  settle();
  EXPECT_FALSE(tour()->active());
  EXPECT_FALSE(tour()->isVisible());
  EXPECT_TRUE(project()->scenario() == mine);
  EXPECT_EQ(project()->undoStack()->index(), index);
  EXPECT_TRUE(project()->isDirty());
  EXPECT_EQ(shown().main.settings.method, Method::Lspb);
  // The tour's steps are still there to redo.
  project()->undoStack()->redo();
  EXPECT_EQ(project()->scenario().planner.method, guidedTour()[0].method);
}

TEST_F(TourTest, LeavingAfterASavedProjectLeavesItClean) {
  QTemporaryDir dir;
  ASSERT_TRUE(window->saveTo(dir.filePath("mine.json")));
  ASSERT_FALSE(project()->isDirty());
  window->startTour();
  settle();
  tour()->next();
  settle();
  EXPECT_TRUE(project()->isDirty());
  tour()->leave(true);
  settle();
  EXPECT_FALSE(project()->isDirty());
}

TEST_F(TourTest, KeepingTheToursScenario) {
  window->startTour();
  settle();
  tour()->next();
  settle();
  const Scenario toured = project()->scenario();
  dialogs->tourAnswer = Dialogs::TourLeaveChoice::Keep;
  button("Leave tour")->click();
  settle();
  EXPECT_FALSE(tour()->active());
  EXPECT_TRUE(project()->scenario() == toured);
}

TEST_F(TourTest, Screenshots) {
  window->startTour();
  settle();
  for (int k = 0; k < tour()->stepCount(); ++k) {
    if (k > 0) tour()->next();
    settle();
    window->timeline()->setTime(0.4 * shown().prepared.knots.duration());
    saveScreenshot(window.get(), QString("tour-step-%1.png").arg(k + 1));
  }
}

}  // namespace
}  // namespace trajlab
