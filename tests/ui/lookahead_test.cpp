// The look-ahead strip under the canvas: it shows core's LookaheadTimeline of the current method at
// the time cursor, changes as the cursor moves (and while playing), and the View menu hides it.
// Screenshots go to $TRAJLAB_SCREENSHOT_DIR when it is set.

#include "lookahead/lookahead_strip.h"
#include "plan/method.h"
#include "plan/segment.h"
#include "screenshot.h"
#include "teach/lookahead_timeline.h"
#include "window_fixture.h"

namespace trajlab {
namespace {

class LookaheadStripTest : public WindowTest {
 protected:
  void useMethod(Method m) {
    Scenario s = project()->scenario();
    s.planner.method = m;
    project()->edit(s, "method");
    settle();
  }
  double midSegment(int i) {
    const auto& t = shown().prepared.knots.time;
    return 0.5 * (t[i] + t[i + 1]);
  }
  // The window and the strip alone, as NAME.png and NAME-strip.png.
  void shoot(const QString& name) {
    saveScreenshot(window.get(), name + ".png");
    saveScreenshot(window->lookahead(), name + "-strip.png");
  }
};

TEST_F(LookaheadStripTest, MovingTheTimeCursorChangesWhatItShows) {
  useMethod(Method::Cubic);
  LookaheadStrip* strip = window->lookahead();
  ASSERT_TRUE(strip->isVisible());
  const LookaheadTimeline expected(shown().main.settings, shown().prepared.jointKnots);

  window->timeline()->setTime(midSegment(0));
  ASSERT_TRUE(strip->state());
  EXPECT_EQ(strip->state()->knotsReceived, 4);
  EXPECT_EQ(strip->state()->keptCoefficients, expected.at(midSegment(0)).keptCoefficients);
  EXPECT_EQ(strip->caption(),
            QString("3-3…3 on-line: received P0…P3 of P0…P8 · executing piece 1 of 8 (block 1, "
                    "P0P1), planned from P0…P3 · 2 planned · holds 2 knots (P2…P3), 16 "
                    "coefficients, %1 bytes")
                .arg(2 * sizeof(HeldKnot<double>) + 16 * 8))
      << strip->caption().toStdString();
  const QImage early = strip->grab().toImage();
  shoot("lookahead-cubic-early");

  window->timeline()->setTime(midSegment(5));
  EXPECT_EQ(strip->state()->knotsReceived, expected.at(midSegment(5)).knotsReceived);
  EXPECT_EQ(strip->state()->knotsReceived, 8);
  EXPECT_EQ(strip->state()->piece, 5);
  EXPECT_TRUE(
      strip->caption().contains("received P0…P7 of P0…P8 · executing piece 6 of 8 "
                                "(block 3, P5P6)"))
      << strip->caption().toStdString();
  const QImage late = strip->grab().toImage();
  EXPECT_NE(early, late);
  shoot("lookahead-cubic-late");

  // A method change re-runs the planner: 3-2(3)…3 has received P0…P7 in segment 5 too (its window
  // P5…P7 ends there), linear interpolation only P0…P6.
  useMethod(Method::Overlapped);
  window->timeline()->setTime(midSegment(5));
  EXPECT_EQ(strip->state()->knotsReceived, 8);
  EXPECT_EQ(strip->state()->block, 5);
  shoot("lookahead-overlapped");
  useMethod(Method::Linear);
  window->timeline()->setTime(midSegment(5));
  EXPECT_EQ(strip->state()->knotsReceived, 7);
  EXPECT_TRUE(strip->caption().startsWith("Linear interpolation on-line: received P0…P6"))
      << strip->caption().toStdString();
}

TEST_F(LookaheadStripTest, FollowsTheCursorWhilePlaying) {
  useMethod(Method::Overlapped);
  LookaheadStrip* strip = window->lookahead();
  window->timeline()->setTime(0);
  const int before = strip->state()->knotsReceived;
  window->timeline()->setPlaying(true);
  // Plays until the cursor has passed 0.2 s (a wall-clock animation: waited for, not timed).
  QTRY_VERIFY_WITH_TIMEOUT(window->timeline()->time() > 0.2, kHangMs);
  window->timeline()->setPlaying(false);
  const double t = window->timeline()->time();
  const LookaheadTimeline expected(shown().main.settings, shown().prepared.jointKnots);
  EXPECT_EQ(strip->state()->knotsReceived, expected.at(t).knotsReceived);
  EXPECT_EQ(strip->state()->piece, expected.at(t).piece);
  EXPECT_GT(strip->state()->knotsReceived, before);
}

TEST_F(LookaheadStripTest, TheViewMenuHidesAndShowsIt) {
  QAction* toggle = menuAction(*window, "&View", "&Look-ahead window");
  ASSERT_NE(toggle, nullptr);
  EXPECT_TRUE(toggle->isChecked());
  toggle->trigger();
  EXPECT_FALSE(window->lookahead()->isVisible());
  toggle->trigger();
  EXPECT_TRUE(window->lookahead()->isVisible());
}

}  // namespace
}  // namespace trajlab
