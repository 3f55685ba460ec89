// GoogleTest main for the OpenGL widget tests (the 3D view): they need a real display (CTest runs
// them under Xvfb on the xcb platform); the GL format must be set before the QApplication exists.

#include <gtest/gtest.h>
#include <QApplication>

#include "common/memory_policy.h"
#include "sim/mujoco_handlers.h"
#include "view3d/gl_support.h"

int main(int argc, char** argv) {
  trajlab::keepFreedMemory();  // as trajlab does: the long run measures its memory
  trajlab::useMujocoGlFormat();
  trajlab::installMujocoHandlers();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("TrajLabTests");
  QApplication::setApplicationName("TrajLabTests");
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
