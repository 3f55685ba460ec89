// The idle window gives the memory kept for re-planning back: once after a quiet spell, again
// only after new activity, and user input or a worker's result starts the spell over.

#include "window/idle_memory_return.h"

#include <gtest/gtest.h>
#include <QMetaObject>
#include <QTest>
#include <QTimer>
#include <QWidget>

#include "support/hang_deadline.h"

namespace trajlab {
namespace {

using std::chrono::milliseconds;

class IdleMemoryReturnTest : public ::testing::Test {
 protected:
  QWidget widget;
  int givenBack = 0;
  IdleMemoryReturn idle{milliseconds(50), [this] { ++givenBack; }};
};

TEST_F(IdleMemoryReturnTest, GivesBackOnceAfterAQuietSpell) {
  EXPECT_FALSE(idle.armed()) << "nothing to give back before any activity";
  QTest::keyClick(&widget, Qt::Key_A);
  EXPECT_TRUE(idle.armed());
  QTRY_COMPARE_WITH_TIMEOUT(givenBack, 1, kHangMs);
  EXPECT_FALSE(idle.armed());
  QTest::qWait(200);  // four quiet spells without activity
  EXPECT_EQ(givenBack, 1);
}

TEST_F(IdleMemoryReturnTest, UserInputArmsItAgain) {
  QTest::mouseClick(&widget, Qt::LeftButton);
  QTRY_COMPARE_WITH_TIMEOUT(givenBack, 1, kHangMs);
  QTest::mouseMove(&widget, QPoint(5, 5));
  QTest::keyClick(&widget, Qt::Key_B);
  EXPECT_TRUE(idle.armed());
  QTRY_COMPARE_WITH_TIMEOUT(givenBack, 2, kHangMs);
}

TEST_F(IdleMemoryReturnTest, AWorkersDeliveryCountsAsActivity) {
  // A queued call, as a background job's result reaches the GUI thread.
  bool delivered = false;
  QMetaObject::invokeMethod(
      &widget, [&] { delivered = true; }, Qt::QueuedConnection);
  EXPECT_FALSE(idle.armed());
  QTRY_VERIFY_WITH_TIMEOUT(delivered, kHangMs);
  EXPECT_TRUE(idle.armed() || givenBack == 1);  // armed, unless the spell has already passed
  QTRY_COMPARE_WITH_TIMEOUT(givenBack, 1, kHangMs);
}

TEST_F(IdleMemoryReturnTest, PaintsAndTimersAloneDoNot) {
  widget.update();
  QTimer::singleShot(10, &widget, [] {});
  QTest::qWait(200);
  EXPECT_EQ(givenBack, 0);
  EXPECT_FALSE(idle.armed());
}

}  // namespace
}  // namespace trajlab
