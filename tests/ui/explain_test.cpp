// The Explain dock: the current method in plain words, following a method change; screenshots
// written to $TRAJLAB_SCREENSHOT_DIR when it is set (to look at them).

#include <QDockWidget>
#include <QMenuBar>
#include <QScrollBar>
#include <QTextBlock>
#include <QTextDocument>

#include "explain/explanation_view.h"
#include "plan/method.h"
#include "plan/method_info.h"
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
  // In Learn, the workspace it belongs to.
  const auto window = makeWindow(nullptr);
  window->showWorkspace("learn");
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

// Every fragment of the text the view shows, with its format.
std::vector<QTextFragment> fragments(const ExplanationView* view) {
  std::vector<QTextFragment> out;
  for (QTextBlock b = view->document()->begin(); b.isValid(); b = b.next())
    for (auto it = b.begin(); !it.atEnd(); ++it) out.push_back(it.fragment());
  return out;
}

void showMethod(MainWindow* window, Method method) {
  Scenario s = window->project()->scenario();
  s.planner.method = method;
  window->project()->edit(s, "Method");
}

// Every method's page typeset: no markup left in the text (setting keys, in a monospace font,
// keep their underscores), sub- and superscripts and italic variables where formulas are, and no
// font size of its own anywhere (the text follows the application's font).
TEST(ExplainDock, EveryMethodTypesetWithoutMarkup) {
  const auto window = makeWindow(nullptr);
  for (const MethodInfo& info : allMethods()) {
    SCOPED_TRACE(std::string(info.id));
    showMethod(window.get(), info.method);
    ASSERT_EQ(window->explanation()->method(), info.method);
    int scripts = 0, italics = 0;
    for (const QTextFragment& f : fragments(window->explanation())) {
      const QTextCharFormat format = f.charFormat();
      EXPECT_FALSE(format.hasProperty(QTextFormat::FontPointSize)) << f.text().toStdString();
      EXPECT_FALSE(format.hasProperty(QTextFormat::FontPixelSize)) << f.text().toStdString();
      scripts += format.verticalAlignment() == QTextCharFormat::AlignSubScript ||
                 format.verticalAlignment() == QTextCharFormat::AlignSuperScript;
      italics += format.fontItalic();
      if (QFontInfo(format.font()).fixedPitch()) continue;  // a setting key
      for (const char* markup : {"_", "^", "\\", "{", "}", "$", "`"})
        EXPECT_FALSE(f.text().contains(markup)) << markup << " in " << f.text().toStdString();
    }
    EXPECT_GT(scripts, 0);
    EXPECT_GT(italics, 0);
  }
}

// A larger application font (the presentation mode) enlarges the whole page, formulas included.
TEST(ExplainDock, FollowsALargerFont) {
  const auto window = makeWindow(nullptr);
  showMethod(window.get(), Method::LspbCubic);
  ExplanationView* view = window->explanation();
  view->document()->setTextWidth(2000);  // no wrapping: the height is the lines'
  const double normal = view->document()->size().height();
  QFont large = view->font();
  large.setPointSizeF(large.pointSizeF() * 2);
  view->setFont(large);
  EXPECT_EQ(view->document()->defaultFont().pointSizeF(), large.pointSizeF());
  view->document()->setTextWidth(2000);
  EXPECT_GT(view->document()->size().height(),
            1.5 * normal);  // margins and rules keep their pixels
  // As a teacher would see it at 1.5 times the font (the LSPB cases and eq. 10's fractions).
  large.setPointSizeF(large.pointSizeF() * 0.75);
  view->setFont(large);
  auto* dock = window->findChild<QDockWidget*>("explain");
  dock->setFloating(true);
  dock->resize(700, 900);
  view->verticalScrollBar()->setValue(view->verticalScrollBar()->maximum() / 2);
  saveScreenshot(dock, "explain-typeset-large-font.png");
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

// The whole explanation of methods with fractions, cases and aligned lines (4-3-4…, LSPB + 3-3…3,
// 3-2(3)…3), in the dock at its width in the window at 1366×768, as tall as the text.
TEST(ExplainDock, TypesetScreenshots) {
  // In Learn, the workspace it belongs to.
  const auto window = makeWindow(nullptr);
  window->showWorkspace("learn");
  auto* dock = window->findChild<QDockWidget*>("explain");
  dock->setFloating(true);
  for (const auto& [method, name] :
       {std::pair{Method::Block434, "block-434"}, std::pair{Method::LspbCubic, "lspb-cubic"},
        std::pair{Method::Overlapped, "overlapped"}}) {
    showMethod(window.get(), method);
    ExplanationView* view = window->explanation();
    dock->resize(540, 600);
    view->document()->setTextWidth(view->viewport()->width());
    dock->resize(540, static_cast<int>(view->document()->size().height()) + 60);
    saveScreenshot(dock, QString("explain-typeset-%1.png").arg(name));
  }
}

}  // namespace
}  // namespace trajlab
