#include "import/drawing.h"

#include <gtest/gtest.h>

#include <numbers>

namespace trajlab {
namespace {

constexpr double kPi = std::numbers::pi;

// A square side of 1 m and a half circle of radius 1 m back to the start.
TEST(Drawing, ASubPathsLengthSumsItsLinesAndArcs) {
  SubPath path;
  path.start = Vec2(0, 0);
  path.pieces.push_back({PathPiece::Kind::Line, Vec2(2, 0), Vec2::Zero(), true});
  path.pieces.push_back({PathPiece::Kind::Arc, Vec2(0, 0), Vec2(1, 0), true});
  EXPECT_NEAR(subPathLength(path), 2 + kPi, 1e-12);
}

TEST(Drawing, AnArcsLengthFollowsItsDirection) {
  SubPath ccw;
  ccw.start = Vec2(1, 0);
  ccw.pieces.push_back({PathPiece::Kind::Arc, Vec2(0, 1), Vec2(0, 0), true});
  EXPECT_NEAR(subPathLength(ccw), kPi / 2, 1e-12);
  SubPath cw = ccw;
  cw.pieces[0].ccw = false;
  EXPECT_NEAR(subPathLength(cw), 3 * kPi / 2, 1e-12);
}

TEST(Drawing, AnArcThatEndsWhereItStartsIsAFullTurn) {
  SubPath circle;
  circle.start = Vec2(0.5, 0);
  circle.pieces.push_back({PathPiece::Kind::Arc, Vec2(0.5, 0), Vec2(0, 0), false});
  EXPECT_NEAR(subPathLength(circle), 2 * kPi * 0.5, 1e-12);
}

}  // namespace
}  // namespace trajlab
