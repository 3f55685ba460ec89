// The Explain dock: the current method in plain words, following a method change; screenshots
// written to $TRAJLAB_SCREENSHOT_DIR when it is set (to look at them).

#include <QDockWidget>
#include <QMenuBar>
#include <QScrollBar>

#include "explain/explanation_view.h"
#include "plan/method.h"
#include "screenshot.h"
#include "teach/method_explanation.h"
#include "window_fixture.h"

namespace trajlab {
namespace {

bool shows(const ExplanationView* view, Method method) {
  return view->toPlainText().contains(QString::fromStdString(explain(method).summary));
}

TEST(ExplainDock, ShowsTheCurrentMethodAndFollowsAChange) {
  const auto window = makeWindow(nullptr);
  ExplanationView* view = window->explanation();
  ASSERT_NE(view, nullptr);
  const Method first = window->project()->scenario().planner.method;
  EXPECT_EQ(view->method(), first);
  EXPECT_TRUE(shows(view, first));

  Scenario s = window->project()->scenario();
  s.planner.method = Method::Lspb;
  window->project()->edit(s, "Method LSPB");
  EXPECT_EQ(view->method(), Method::Lspb);
  EXPECT_TRUE(shows(view, Method::Lspb));
  EXPECT_FALSE(shows(view, first));
  EXPECT_TRUE(view->toPlainText().contains("Eq. 17"));  // its misprints

  window->project()->undoStack()->undo();
  EXPECT_TRUE(shows(view, first));
}

TEST(ExplainDock, TabbedOnTheRightAndInTheViewMenu) {
  const auto window = makeWindow(nullptr);
  auto* dock = window->findChild<QDockWidget*>("explain");
  ASSERT_NE(dock, nullptr);
  EXPECT_EQ(dock->widget(), window->explanation());
  EXPECT_EQ(window->dockWidgetArea(dock), Qt::RightDockWidgetArea);
  EXPECT_FALSE(window->tabifiedDockWidgets(dock).isEmpty());
  bool inViewMenu = false;
  for (QAction* menu : window->menuBar()->actions())
    if (menu->menu() && menu->text() == "&View")
      for (QAction* a : menu->menu()->actions()) inViewMenu |= a == dock->toggleViewAction();
  EXPECT_TRUE(inViewMenu);
}

// The window with the Explain tab raised, and the dock alone at its smallest size.
TEST(ExplainDock, Screenshots) {
  const auto window = makeWindow(nullptr);
  ASSERT_TRUE(window->raiseDock("explain"));
  saveScreenshot(window.get(), "explain-window.png");
  auto* dock = window->findChild<QDockWidget*>("explain");
  dock->setFloating(true);
  dock->resize(dock->minimumSizeHint());
  saveScreenshot(dock, "explain-dock-minimum.png");
  // The longest equations (LSPB) at the smallest size.
  Scenario s = window->project()->scenario();
  s.planner.method = Method::Lspb;
  window->project()->edit(s, "Method LSPB");
  window->explanation()->verticalScrollBar()->setValue(
      window->explanation()->verticalScrollBar()->maximum() * 2 / 3);
  saveScreenshot(dock, "explain-dock-minimum-lspb.png");
}

}  // namespace
}  // namespace trajlab
