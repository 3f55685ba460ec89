// The core's messages reach the window in its display units (cm, °/s²), not in m and rad: each
// message form the core writes, converted.

#include "shared/display_units.h"

#include <gtest/gtest.h>

namespace trajlab {
namespace {

std::string shown(const std::string& core) {
  return inDisplayUnits(core).toStdString();
}

TEST(DisplayUnits, MessagesInTheWindowWereInMetresAndRadians) {
  EXPECT_EQ(shown("path at s = 0.705325 m of 0.716 m: leaves the reachable annulus 0.068 m ≤ r ≤ "
                  "0.656 m at point (0.496, -0.429325) m"),
            "path at s = 70.5325 cm of 71.6 cm: leaves the reachable annulus 6.8 cm ≤ r ≤ "
            "65.6 cm at point (49.6, -42.9325) cm");
  EXPECT_EQ(shown("robot.l1 = -0.3 must be positive and at most 10 [m]"),
            "robot.l1 = -30 cm must be positive and at most 1000 cm");
  EXPECT_EQ(shown("timing.speed = 0 must be positive [m/s]"),
            "timing.speed = 0 cm/s must be positive");
  EXPECT_EQ(shown("planner.alpha = 0.5 is too small for the first segment: blends of at most "
                  "tf/2 = 0.08 s need at least 2 [rad/s^2]"),
            "planner.alpha = 28.6479 °/s² is too small for the first segment: blends of at most "
            "tf/2 = 0.08 s need at least 114.592 °/s²");
}

TEST(DisplayUnits, WhatHasNoSiLengthOrBracketedUnitIsLeftAsItIs) {
  for (const std::string same :
       {"method 'block-434' needs at least 3 knot segments, got 2",
        "knots.segments = 0 must be an integer from 1 to 1000000",
        "knots: segment 1 (P0 to P1) would last 9.56666e-12 s, less than the 1e-06 s TrajLab plans",
        "cubic spline blocks of m segments", "servo_period = 1e-07 s over a 3.17127 s path"})
    EXPECT_EQ(shown(same), same);
}

}  // namespace
}  // namespace trajlab
