// The window's 3D view under Xvfb: it draws the SCARA where the plans put it at the time cursor,
// and survives resizing and undocking (a new GL context). Also measures its frame rate.

#include <QDockWidget>
#include <QElapsedTimer>
#include <cmath>
#include <iostream>

#include "compare/comparison_table.h"
#include "gl_window_fixture.h"
#include "plan/method.h"
#include "shared/method_text.h"
#include "view3d/overlay_legend.h"

namespace trajlab {
namespace {

class RobotViewTest : public GlWindowTest {
 protected:
  void SetUp() override {
    GlWindowTest::SetUp();
    window->robotView()->topViewAction()->trigger();
    settle();
  }
  QDockWidget* robotDock() {
    for (QDockWidget* d : window->findChildren<QDockWidget*>())
      if (d->objectName() == "view3d") return d;
    return nullptr;
  }
  // Where the world point (x, y, z) [m] lands in the view's image, looking straight down.
  QPoint onScreen(const QImage& image, const Vec2& p, double z) {
    const mjvCamera& c = view->camera();
    const double fovy = 45 * kPi / 180;  // MuJoCo's default vertical field of view
    const double scale =
        image.height() / 2.0 / ((c.distance - (z - c.lookat[2])) * std::tan(fovy / 2));
    return QPoint(static_cast<int>(image.width() / 2.0 + (p.x() - c.lookat[0]) * scale),
                  static_cast<int>(image.height() / 2.0 - (p.y() - c.lookat[1]) * scale));
  }
  // The middle of link 2 at time t, on screen (its top face, z = 0.395 m in the model).
  QPoint link2Middle(const QImage& image, double t) {
    const PlanResult& main = shown().main;
    const Joints q = main.trajectory.at(t).q;
    const Scara& robot = shown().prepared.robot;
    const Vec2 elbow = robot.params().l1 * Vec2(std::cos(q[0]), std::sin(q[0]));
    return onScreen(image, (elbow + robot.forward(q)) / 2, 0.395);
  }
  // The links are orange to yellow; the table is grey, the path dark, the traces in the
  // methods' colours (the current one's magenta here).
  static bool orange(const QImage& image, QPoint at) {
    const QColor c = image.pixelColor(at);
    return c.red() > 150 && c.green() > 100 && c.blue() < c.green() - 40;
  }
  QImage imageAt(double t) {
    window->timeline()->setTime(t);
    QApplication::processEvents();
    return window->robotView()->grabImage();
  }
};

TEST_F(RobotViewTest, DrawsTheLinksWhereThePlanHasThemAndFollowsTheTimeCursor) {
  const double t0 = shown().main.trajectory.startTime(), t1 = shown().main.trajectory.endTime();
  const QImage start = imageAt(t0);
  const QImage end = imageAt(t1);
  if (const char* dir = std::getenv("TRAJLAB_TEST_IMAGES")) {  // to look at them
    start.save(QString(dir) + "/robot_view_start.png");
    end.save(QString(dir) + "/robot_view_end.png");
  }
  ASSERT_FALSE(start.isNull());
  EXPECT_TRUE(orange(start, link2Middle(start, t0)));
  EXPECT_TRUE(orange(end, link2Middle(end, t1)));
  // Where link 2 was at the start is not orange at the end: the arm moved.
  EXPECT_FALSE(orange(end, link2Middle(start, t0)));
  EXPECT_NE(start, end);
}

// Issue 21: the ghost arms could not be told apart. The legend above the view lists exactly the
// methods shown, the current one first, each in its descriptor's colour.
TEST_F(RobotViewTest, TheLegendNamesTheCurrentMethodAndEveryGhostInItsColour) {
  const auto expectLegend = [&](const std::vector<Method>& ghosts) {
    const auto& entries = window->robotView()->legend()->entries();
    ASSERT_EQ(entries.size(), ghosts.size() + 1);
    std::vector<Method> listed;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      EXPECT_EQ(entries[i].ghost, i > 0);
      EXPECT_EQ(entries[i].color, QColor::fromRgb(methodInfo(entries[i].method).color));
      EXPECT_TRUE(window->robotView()->legend()->text().contains(entries[i].color.name()));
      EXPECT_TRUE(window->robotView()->legend()->text().contains(
          methodName(entries[i].method).toHtmlEscaped()));
      if (i > 0) listed.push_back(entries[i].method);
    }
    EXPECT_EQ(entries.front().method, project()->scenario().planner.method);
    EXPECT_EQ(listed, ghosts);
    EXPECT_TRUE(window->robotView()->legend()->isVisible());
  };
  expectLegend({});
  window->comparison()->setOverlay({Method::Cubic, Method::Lspb});
  emit window->comparison()->overlayChanged();
  settle();
  std::vector<Method> shownGhosts;
  for (const MethodOutcome& o : shown().overlays)
    if (o.result) shownGhosts.push_back(o.method);
  ASSERT_EQ(shownGhosts.size(), 2u);
  expectLegend(shownGhosts);
  if (const char* dir = std::getenv("TRAJLAB_TEST_IMAGES"))
    window->grab().save(QString(dir) + "/robot_view_legend.png");
  window->comparison()->setOverlay({});
  emit window->comparison()->overlayChanged();
  settle();
  expectLegend({});
}

TEST_F(RobotViewTest, DoubleClickCentresOnTheLinkAndResetComesBack) {
  const double t = shown().main.trajectory.startTime();
  const QImage image = imageAt(t);
  const QPoint at = link2Middle(image, t) / view->devicePixelRatioF();
  const mjvCamera before = view->camera();
  QTest::mouseDClick(view, Qt::LeftButton, {}, at);
  // The look-at point is now on link 2 (its top face, 0.395 m above the table).
  const mjvCamera& after = view->camera();
  EXPECT_NEAR(after.lookat[2], 0.395, 0.01);
  EXPECT_GT(std::hypot(after.lookat[0] - before.lookat[0], after.lookat[1] - before.lookat[1]),
            0.1);
  window->robotView()->topViewAction()->trigger();
  EXPECT_DOUBLE_EQ(view->camera().lookat[0], before.lookat[0]);
  EXPECT_DOUBLE_EQ(view->camera().lookat[2], before.lookat[2]);
}

TEST_F(RobotViewTest, OverlayMethodsAddGhostsAndAnotherMethodRedraws) {
  const double t = 0.3 * shown().main.trajectory.endTime();
  const QImage alone = imageAt(t);
  ViewState state = window->viewState();
  state.overlay = {Method::Lspb, Method::Cubic};
  window->applyViewState(state);
  settle();
  ASSERT_EQ(shown().overlays.size(), 2u);
  const QImage ghosts = imageAt(t);
  EXPECT_NE(ghosts, alone);
  pickMethod(Method::Linear);
  EXPECT_NE(imageAt(t), ghosts);
}

TEST_F(RobotViewTest, SurvivesResizeAndUndocking) {
  const double t = shown().main.trajectory.startTime();
  window->resize(700, 500);
  QApplication::processEvents();
  window->resize(1400, 900);
  QApplication::processEvents();
  QImage image = imageAt(t);
  EXPECT_TRUE(orange(image, link2Middle(image, t)));
  // Undocked into a window of its own (Qt makes a new GL context), larger than before, and back.
  QDockWidget* dock = robotDock();
  ASSERT_NE(dock, nullptr);
  dock->setFloating(true);
  dock->resize(1000, 800);
  QApplication::processEvents();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(dock));
  image = imageAt(t);
  EXPECT_TRUE(orange(image, link2Middle(image, t)));
  dock->setFloating(false);
  QApplication::processEvents();
  image = imageAt(t);
  EXPECT_TRUE(orange(image, link2Middle(image, t)));
}

TEST_F(RobotViewTest, FrameRateAt900x700) {
  QDockWidget* dock = robotDock();
  dock->setFloating(true);
  QApplication::processEvents();
  view->resize(900, 700);
  dock->resize(dock->size() + (QSize(900, 700) - view->size()));
  QApplication::processEvents();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(dock));
  window->robotView()->resetViewAction()->trigger();
  // Playback: every frame a new time, rendered and shown (frameSwapped), for about 3 s.
  const double t0 = shown().main.trajectory.startTime(), t1 = shown().main.trajectory.endTime();
  int frames = 0;
  QObject::connect(view, &QOpenGLWidget::frameSwapped, view, [&] { ++frames; });
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < 3000) {
    window->robotView()->setTime(t0 + std::fmod(clock.elapsed() * 1e-3, t1 - t0));
    QApplication::processEvents();
  }
  const double fps = frames / (clock.elapsed() * 1e-3);
  std::cout << "3D view at " << view->width() << "x" << view->height() << ": " << fps
            << " frames/s (last frame " << view->lastFrameMs() << " ms)\n";
  RecordProperty("fps", std::to_string(fps));
  // Playback draws frames; how many a second is a figure (printed), not asserted: the machine is
  // shared (the target is 30 on an idle one).
  EXPECT_GE(frames, 2);
}

}  // namespace
}  // namespace trajlab
