#pragma once
// The window tests' fixture with the 3D view shown (OpenGL: under Xvfb on the xcb platform).

#include "view3d/gl_support.h"
#include "view3d/mujoco_view.h"
#include "view3d/robot_view.h"
#include "window_fixture.h"

namespace trajlab {

class GlWindowTest : public WindowTest {
 protected:
  void SetUp() override {
    ASSERT_EQ(openGlUnavailableReason(), QString()) << "run under Xvfb on the xcb platform";
    WindowTest::SetUp();
    ASSERT_TRUE(window->showRobotView());
    view = window->robotView()->view();
    ASSERT_NE(view, nullptr);
  }
  MujocoView* view = nullptr;
};

}  // namespace trajlab
