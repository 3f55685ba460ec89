// trajlab's last resort on Qt's notify path: an exception that an event handler lets through ends
// the event loop with exit status 1 and one message on standard error (Qt cannot carry it across
// its event loop; without the last resort the program ends in std::terminate).

#include <gtest/gtest.h>

#include <QEvent>
#include <stdexcept>

#include "last_resort_application.h"

namespace trajlab {
namespace {

class ThrowingObject : public QObject {
 protected:
  bool event(QEvent* event) override {
    if (event->type() == QEvent::User) throw std::runtime_error("std::vector::reserve");
    return QObject::event(event);
  }
};

TEST(GuiLastResort, ExceptionFromAnEventHandlerEndsTheLoopWithExit1) {
  int argc = 1;
  char name[] = "trajlab";
  char* argv[] = {name, nullptr};
  LastResortApplication app(argc, argv);
  app.setInteractive(false);
  ThrowingObject object;
  QCoreApplication::postEvent(&object, new QEvent(QEvent::User));
  QCoreApplication::postEvent(&object, new QEvent(QEvent::User));  // reported once
  testing::internal::CaptureStderr();
  const int code = QApplication::exec();
  EXPECT_EQ(code, 1);
  EXPECT_EQ(testing::internal::GetCapturedStderr(),
            "trajlab: stopped by an unexpected internal error (a bug in TrajLab: please report it "
            "with what you did)\n");
}

}  // namespace
}  // namespace trajlab
