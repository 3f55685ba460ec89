// MujocoView on a throwaway one-link model: it renders, the image follows the pose, resizing and
// reparenting (a new GL context) keep it rendering.

#include <gtest/gtest.h>
#include <QApplication>
#include <QImage>
#include <QMainWindow>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "sim/mujoco_handlers.h"
#include "view3d/gl_support.h"
#include "view3d/mujoco_view.h"

namespace trajlab {
namespace {

// A red link on a hinge about z, over a grey floor.
constexpr const char* kOneLink = R"(<mujoco>
  <visual><global offwidth="320" offheight="240"/></visual>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom type="plane" size="1 1 0.01" rgba="0.5 0.5 0.5 1"/>
    <body pos="0 0 0.05">
      <joint type="hinge" axis="0 0 1"/>
      <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.03" rgba="1 0 0 1"/>
    </body>
  </worldbody>
</mujoco>)";

struct Model {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  Model() {
    QTemporaryDir dir;
    const std::string file = dir.filePath("one_link.xml").toStdString();
    std::ofstream(file) << kOneLink;
    char error[1000] = "";
    m = mj_loadXML(file.c_str(), nullptr, error, sizeof error);
    if (!m) throw std::runtime_error(error);
    d = mj_makeData(m);
  }
  ~Model() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  void setAngle(double q) {
    d->qpos[0] = q;
    mj_forward(m, d);
  }
};

mjvCamera topCamera() {
  mjvCamera c;
  mjv_defaultCamera(&c);
  c.lookat[0] = c.lookat[1] = c.lookat[2] = 0;
  c.distance = 1.0;
  c.azimuth = 90;
  c.elevation = -89.9;
  return c;
}

// Red pixels in the left and right halves of the image.
std::pair<int, int> redHalves(const QImage& image) {
  int left = 0, right = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (c.red() > 120 && c.green() < 60 && c.blue() < 60)
        ++(x < image.width() / 2 ? left : right);
    }
  return {left, right};
}

QImage render(MujocoView& view) {
  view.update();
  QApplication::processEvents();
  return view.grabFramebuffer();
}

class MujocoViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(openGlUnavailableReason(), QString()) << "run under Xvfb on the xcb platform";
  }
  void TearDown() override {
    for (const std::string& w : takeMujocoWarnings()) ADD_FAILURE() << w;
  }
};

TEST_F(MujocoViewTest, RendersTheLinkWhereThePoseHasIt) {
  Model model;
  MujocoView view;
  view.resize(400, 300);
  view.setModel(model.m, model.d);
  view.setCamera(topCamera());
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));

  model.setAngle(0);  // the link points to +x: the image's right
  const QImage right = render(view);
  ASSERT_EQ(right.size(), QSize(400, 300) * view.devicePixelRatio());
  const auto [l0, r0] = redHalves(right);
  EXPECT_GT(r0, 500);
  EXPECT_LT(l0, r0 / 10);  // the capsule's round end reaches past the axis

  model.setAngle(M_PI);  // to −x: the left
  const auto [l1, r1] = redHalves(render(view));
  EXPECT_GT(l1, 500);
  EXPECT_LT(r1, l1 / 10);
}

TEST_F(MujocoViewTest, ResizeBeyondTheOffscreenBufferAndReparentKeepRendering) {
  Model model;
  model.setAngle(0);
  QMainWindow window;
  auto* view = new MujocoView;
  view->setModel(model.m, model.d);
  view->setCamera(topCamera());
  window.setCentralWidget(view);
  window.resize(300, 200);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  render(*view);
  // Larger than the model's offscreen buffer (320 × 240): the render context is made anew.
  window.resize(900, 700);
  QApplication::processEvents();
  EXPECT_GT(redHalves(render(*view)).second, 2000);
  // Into a window of its own and back: Qt makes a new GL context each time.
  view->setParent(nullptr);
  view->resize(500, 400);
  view->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(view));
  EXPECT_GT(redHalves(render(*view)).second, 500);
  window.setCentralWidget(view);
  QApplication::processEvents();
  EXPECT_GT(redHalves(render(*view)).second, 500);
}

}  // namespace
}  // namespace trajlab
