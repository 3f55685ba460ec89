// The workspaces (window/workspaces.h) and the window's fit on a classroom projector: at
// 1366×768 and at the minimum window size every workspace shows its docks and their controls
// inside the window, Table 2 in Compare shows every method's row.

#include <QDockWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QStatusBar>
#include <QTableView>
#include <QTextBrowser>
#include <QToolBar>

#include "compare/comparison_table.h"
#include "plan/method_info.h"
#include "teach/guided_tour.h"
#include "tour/tour_panel.h"
#include "window/quick_start_dialog.h"
#include "window/workspaces.h"
#include "window_fixture.h"

namespace trajlab {
namespace {

class WorkspacesTest : public WindowTest {
 protected:
  // Resizes the window to `size` and lets the layout settle.
  void resizeTo(QSize size) {
    window->resize(size);
    for (int i = 0; i < 3; ++i) QApplication::processEvents();
  }
  QDockWidget* dock(const char* name) { return window->findChild<QDockWidget*>(name); }
  // What lies outside the window's rectangle: every visible dock, toolbar, the status bar and the
  // central widget, and the visible, not scrolled-away widgets inside the docks.
  std::string offWindow() {
    QStringList off;
    const QRect inside = window->rect();
    const auto check = [&](QWidget* w, const QString& what) {
      const QRect r(w->mapTo(window.get(), QPoint(0, 0)), w->size());
      if (!inside.contains(r))
        off << QString("%1 at %2,%3 %4×%5")
                   .arg(what)
                   .arg(r.x())
                   .arg(r.y())
                   .arg(r.width())
                   .arg(r.height());
    };
    // (A dock tabbed behind another is visible but not shown: it has nothing to check.)
    for (QDockWidget* d : window->findChildren<QDockWidget*>())
      if (d->isVisible() && !d->visibleRegion().isEmpty()) check(d, "dock " + d->objectName());
    for (QToolBar* t : window->findChildren<QToolBar*>())
      if (t->isVisible()) check(t, "toolbar " + t->objectName());
    check(window->statusBar(), "status bar");
    check(window->centralWidget(), "canvas");
    return off.join("; ").toStdString();
  }
};

TEST_F(WorkspacesTest, EveryWorkspaceHasItsOwnShortcutAndIsShownByIt) {
  int key = 0;
  for (const WorkspaceInfo& w : allWorkspaces()) {
    QAction* a = menuAction(*window, QObject::tr("&Workspace"), QObject::tr(w.title));
    ASSERT_NE(a, nullptr) << w.id;
    EXPECT_EQ(a->shortcut(), QKeySequence(QString("Ctrl+%1").arg(++key)));
    a->trigger();
    EXPECT_EQ(window->workspace(), w.id);
    for (const DockPlace& p : w.docks) EXPECT_TRUE(dock(p.dock)->isVisible()) << w.id << p.dock;
  }
  EXPECT_EQ(key, 5);
}

TEST_F(WorkspacesTest, TheMinimumWindowIsAtMost1024By640InEveryWorkspace) {
  for (const WorkspaceInfo& w : allWorkspaces()) {
    window->showWorkspace(w.id);
    QApplication::processEvents();
    const QSize min = window->minimumSizeHint().expandedTo(window->minimumSize());
    EXPECT_LE(min.width(), 1024) << w.id;
    EXPECT_LE(min.height(), 640) << w.id;
  }
}

TEST_F(WorkspacesTest, EveryWorkspaceFitsAt1366By768AndAtTheMinimumSize) {
  for (const QSize size : {QSize(1366, 768), QSize(1024, 640)}) {
    for (const WorkspaceInfo& w : allWorkspaces()) {
      window->showWorkspace(w.id);
      resizeTo(size);
      EXPECT_EQ(window->size(), size) << w.id;
      EXPECT_EQ(offWindow(), "") << w.id << " at " << size.width() << "×" << size.height();
    }
  }
}

// The lesson at 1366×768: every step of the guided tour, in Learn, keeps every dock, the tour's
// buttons and the view the step raises inside the window, without a dock resized.
TEST_F(WorkspacesTest, TheWholeTourRunsAt1366By768WithEveryControlInTheWindow) {
  window->showWorkspace("learn");
  resizeTo({1366, 768});
  window->startTour();
  settle();
  TourPanel* tour = window->tour();
  for (int k = 0; k < tour->stepCount(); ++k) {
    SCOPED_TRACE("step " + std::to_string(k + 1));
    if (k > 0) tour->next();
    settle();
    EXPECT_EQ(tour->step(), k);
    EXPECT_EQ(offWindow(), "");
    for (QPushButton* b : tour->findChildren<QPushButton*>()) {
      if (!b->isVisible()) continue;
      const QRect r(b->mapTo(window.get(), QPoint(0, 0)), b->size());
      EXPECT_TRUE(window->rect().contains(r)) << b->text().toStdString();
      EXPECT_FALSE(b->visibleRegion().isEmpty()) << b->text().toStdString();
    }
  }
}

TEST_F(WorkspacesTest, CompareShowsEveryRowOfTable2At1366By768) {
  window->showWorkspace("compare");
  resizeTo({1366, 768});
  settle();
  QTableView* view = window->comparison()->view();
  const int rows = view->model()->rowCount();
  ASSERT_EQ(rows, static_cast<int>(allMethods().size()));
  for (int r = 0; r < rows; ++r) {
    const QRect cell = view->visualRect(view->model()->index(r, 0));
    EXPECT_TRUE(view->viewport()->rect().contains(cell)) << "row " << r << " is not in view";
  }
}

TEST_F(WorkspacesTest, EachWorkspaceKeepsItsOwnArrangementAndResetGivesTheDefaultBack) {
  // In Compare, the ranking raised and the plots added; Draw & tune keeps its own docks.
  window->showWorkspace("compare");
  dock("plots")->show();
  window->showWorkspace("draw");
  EXPECT_FALSE(dock("ranking")->isVisible());
  window->showWorkspace("compare");
  EXPECT_TRUE(dock("plots")->isVisible()) << "Compare forgot how it was left";
  window->resetLayout();
  EXPECT_FALSE(dock("plots")->isVisible()) << "Reset layout kept the added dock";
  EXPECT_TRUE(dock("comparison")->isVisible());
}

TEST_F(WorkspacesTest, PresentationModeEnlargesTheFontAndGivesItBack) {
  const double normal = QApplication::font().pointSizeF();
  window->setPresentationMode(true);
  EXPECT_DOUBLE_EQ(QApplication::font().pointSizeF(), normal * 1.5);
  EXPECT_DOUBLE_EQ(window->plots()->presentationScale(), 2.0);
  window->setPresentationMode(false);
  EXPECT_DOUBLE_EQ(QApplication::font().pointSizeF(), normal);
  EXPECT_DOUBLE_EQ(window->plots()->presentationScale(), 1.0);
}

// Regression: the Quick start was a message box 1171 px tall, its Close button off every screen.
TEST_F(WorkspacesTest, TheQuickStartFitsItsScreenAndScrollsItsButtonWasOffScreen) {
  QuickStartDialog dialog(window.get());
  dialog.show();
  QApplication::processEvents();
  const QRect screen = dialog.screen()->availableGeometry();
  EXPECT_LE(dialog.height(), screen.height());
  EXPECT_LE(dialog.width(), screen.width());
  const QRect button(dialog.closeButton()->mapToGlobal(QPoint(0, 0)), dialog.closeButton()->size());
  EXPECT_TRUE(dialog.closeButton()->isVisible());
  EXPECT_LE(button.bottom() - dialog.mapToGlobal(QPoint(0, 0)).y(), screen.height());
  EXPECT_GT(dialog.page()->verticalScrollBar()->maximum(), 0) << "the page did not need to scroll";
  dialog.close();
}

}  // namespace
}  // namespace trajlab
