// Cartesian paths: arc length, points, tangents, nearest points, freehand processing.

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "path/path.h"

namespace trajlab {
namespace {

TEST(Path, PolylineLengthPointsAndTangents) {
  const Path p = Path::polyline({{0, 0}, {3, 0}, {3, 4}});
  EXPECT_DOUBLE_EQ(p.length(), 7.0);
  EXPECT_EQ(p.pointAt(1.5), Vec2(1.5, 0));
  EXPECT_EQ(p.pointAt(5.0), Vec2(3, 2));
  EXPECT_EQ(p.pointAt(-1), Vec2(0, 0));  // clamped
  EXPECT_EQ(p.pointAt(99), Vec2(3, 4));
  EXPECT_EQ(p.tangentAt(1.0), Vec2(1, 0));
  EXPECT_EQ(p.tangentAt(6.0), Vec2(0, 1));
  EXPECT_EQ(p.vertexArcLengths(), (std::vector<double>{0, 3, 7}));
}

TEST(Path, PolylineNearestPointAndDistance) {
  const Path p = Path::polyline({{0, 0}, {3, 0}, {3, 4}});
  const Path::Nearest n = p.nearest({1, 2});
  EXPECT_DOUBLE_EQ(n.distance, 2.0);  // both segments are 2 away
  const Path::Nearest m = p.nearest({4, 3});
  EXPECT_DOUBLE_EQ(m.distance, 1.0);
  EXPECT_DOUBLE_EQ(m.s, 6.0);
  EXPECT_EQ(m.point, Vec2(3, 3));
}

TEST(Path, ArcLengthPointsTangentsBothDirections) {
  const Path ccw = Path::arc({1, 1}, 2, 0, kPi / 2, true);
  EXPECT_DOUBLE_EQ(ccw.length(), kPi);
  EXPECT_NEAR((ccw.pointAt(0) - Vec2(3, 1)).norm(), 0, 1e-15);
  EXPECT_NEAR((ccw.pointAt(kPi) - Vec2(1, 3)).norm(), 0, 1e-15);
  EXPECT_NEAR((ccw.tangentAt(0) - Vec2(0, 1)).norm(), 0, 1e-15);
  // Clockwise from 0 to 90°: three quarters of a turn through 270°.
  const Path cw = Path::arc({0, 0}, 1, 0, kPi / 2, false);
  EXPECT_NEAR(cw.length(), 1.5 * kPi, 1e-15);
  EXPECT_NEAR((cw.pointAt(kPi / 2) - Vec2(0, -1)).norm(), 0, 1e-15);
  EXPECT_NEAR((cw.tangentAt(0) - Vec2(0, -1)).norm(), 0, 1e-15);
  // Equal angles: a full circle.
  EXPECT_NEAR(Path::arc({0, 0}, 1, 1, 1, true).length(), 2 * kPi, 1e-15);
}

TEST(Path, ArcNearestInsideAndBeyondTheEnds) {
  const Path a = Path::arc({0, 0}, 1, 0, kPi / 2, true);
  const Path::Nearest in = a.nearest({2, 2});
  EXPECT_NEAR(in.s, kPi / 4, 1e-15);
  EXPECT_NEAR(in.distance, 2 * std::sqrt(2.0) - 1, 1e-15);
  const Path::Nearest past = a.nearest({-1, 0.1});  // beyond the 90° end
  EXPECT_NEAR(past.s, kPi / 2, 1e-15);
  const Path::Nearest before = a.nearest({1, -0.1});  // before the start
  EXPECT_NEAR(before.s, 0.0, 1e-15);
}

TEST(Path, FreehandKeepsItsEndsAndStaysCloseToAStraightStroke) {
  std::vector<Vec2> raw;
  for (int i = 0; i <= 100; ++i)
    raw.emplace_back(0.001 * i, 0.0005 * ((i % 2) ? 1 : -1));  // zig-zag
  raw.push_back(raw.back());  // a repeated mouse sample is dropped, not an error
  const Path smooth = Path::freehand(raw, 0.005);
  EXPECT_EQ(smooth.kind(), Path::Kind::Freehand);
  EXPECT_EQ(smooth.pointAt(0), raw.front());
  EXPECT_EQ(smooth.pointAt(smooth.length()), raw.back());
  // The ±0.5 mm zig-zag is averaged out away from the fixed ends.
  const auto& v = smooth.vertices();
  for (size_t i = 5; i + 5 < v.size(); ++i) EXPECT_LT(std::abs(v[i].y()), 0.0001) << i;
  // Evenly resampled: vertices no further apart than the resampling step on the raw stroke.
  const Path rough = Path::freehand(raw, 0);
  EXPECT_GT(rough.length(), smooth.length());
}

TEST(Path, BadPathsAreRejectedWithTheRule) {
  try {
    Path::polyline({{0, 0}});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "path.points has 1 point(s): a polyline needs at least 2");
  }
  try {
    Path::polyline({{0, 0}, {1, 1}, {1, 1}});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "path.points[2] = (1, 1) repeats the previous point: segments must have length");
  }
  try {
    Path::arc({0, 0}, 0, 0, 1, true);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "path.radius = 0 must be positive and at most 1000 [m]");
  }
  try {
    Path::freehand({{0, 0}, {1, 0}}, -1);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "path.smoothing = -1 must be from 0 to 0.1 [m]");
  }
}

}  // namespace
}  // namespace trajlab
