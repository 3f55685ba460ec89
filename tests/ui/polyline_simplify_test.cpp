// The 3D view's polyline simplification: straight runs become one segment, corners stay, and
// every dropped point lies within the tolerance of what is drawn.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "view3d/polyline_simplify.h"

namespace trajlab {
namespace {

constexpr double kTolerance = 0.0005;  // [m]

// The distance of p from the polyline `line` [m].
double distanceToPolyline(const Point3& p, const std::vector<Point3>& line) {
  double best = INFINITY;
  for (size_t i = 1; i < line.size(); ++i) {
    const Point3 &a = line[i - 1], &b = line[i];
    double ab2 = 0, t = 0;
    for (int k = 0; k < 3; ++k) {
      ab2 += (b[k] - a[k]) * (b[k] - a[k]);
      t += (b[k] - a[k]) * (p[k] - a[k]);
    }
    t = std::clamp(t / ab2, 0.0, 1.0);
    double d2 = 0;
    for (int k = 0; k < 3; ++k) d2 += std::pow(p[k] - a[k] - t * (b[k] - a[k]), 2);
    best = std::min(best, std::sqrt(d2));
  }
  return best;
}

TEST(PolylineSimplify, AStraightRunBecomesOneSegment) {
  std::vector<Point3> line;
  for (int i = 0; i <= 100; ++i) line.push_back({0.3 + 0.002 * i, 0.1 - 0.001 * i, 0.4});
  const std::vector<Point3> kept = simplifyPolyline(line, kTolerance);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept.front(), line.front());
  EXPECT_EQ(kept.back(), line.back());
}

TEST(PolylineSimplify, KeepsTheCornerExactly) {
  std::vector<Point3> line;
  for (int i = 0; i <= 50; ++i) line.push_back({0.004 * i, 0, 0});
  for (int i = 1; i <= 50; ++i) line.push_back({0.2, 0.004 * i, 0});
  const std::vector<Point3> kept = simplifyPolyline(line, kTolerance);
  EXPECT_EQ(kept, (std::vector<Point3>{{0, 0, 0}, {0.2, 0, 0}, {0.2, 0.2, 0}}));
}

TEST(PolylineSimplify, EveryDroppedPointIsWithinTheTolerance) {
  // A wave of 1 cm amplitude over 40 cm, 500 points, as a magnified path error draws it.
  std::vector<Point3> line;
  for (int i = 0; i < 500; ++i)
    line.push_back({0.4 * i / 499, 0.01 * std::sin(6 * M_PI * i / 499), 0.395});
  const std::vector<Point3> kept = simplifyPolyline(line, kTolerance);
  EXPECT_LT(kept.size(), 100u);
  EXPECT_GT(kept.size(), 10u);
  double worst = 0;
  for (const Point3& p : line) worst = std::max(worst, distanceToPolyline(p, kept));
  EXPECT_LE(worst, kTolerance);
}

TEST(PolylineSimplify, TwoPointsOrFewerStayAsTheyAre) {
  const std::vector<Point3> two{{0, 0, 0}, {1, 1, 1}};
  EXPECT_EQ(simplifyPolyline(two, kTolerance), two);
  EXPECT_TRUE(simplifyPolyline({}, kTolerance).empty());
}

}  // namespace
}  // namespace trajlab
