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
       {"knots.segments = 0 must be an integer from 1 to 1000000",
        "knots: segment 1 (P0 to P1) would last 9.56666e-12 s, less than the 1e-06 s TrajLab plans",
        "cubic spline blocks of m segments", "servo_period = 1e-07 s over a 3.17127 s path"})
    EXPECT_EQ(shown(same), same);
}

TEST(DisplayUnits, MessagesMixedIdsWithTheNamesTheWindowShows) {
  EXPECT_EQ(shown("method 'block-434' needs at least 3 knot segments, got 2"),
            "4-3-4… needs at least 3 knot segments, got 2");
  EXPECT_EQ(shown("knots.segments = 1000000: method 'global-spline' plans the whole path as one "
                  "block and holds it, so it takes at most 100000 segments"),
            "knots.segments = 1000000: Global clamped spline plans the whole path as one block "
            "and holds it, so it takes at most 100000 segments");
  EXPECT_EQ(shown("no value of knots.s from 1 to 6 meets joints.1.max_acc_deg_s2 <= 10 for method "
                  "'cubic' (21 values tried)"),
            "no value of knots.s from 1 to 6 meets joints.1.max_acc_deg_s2 <= 10 for 3-3…3 (21 "
            "values tried)");
  // A file's unknown method and the list of the ids a file may hold stay as the file has them.
  const std::string unknown = "unknown planner method 'cubik' (known: linear, cubic, block-434)";
  EXPECT_EQ(shown(unknown), unknown);
}

}  // namespace
}  // namespace trajlab
