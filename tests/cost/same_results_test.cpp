// The faster code paths give the results of the plain ones: the nearest path point by the box tree
// (with or without a starting point) is the one a scan of every segment finds, bit for bit, and a
// path point looked up from a cursor is the binary search's.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "path/path.h"

namespace trajlab {
namespace {

// The first segment at the least distance, scanning every segment in order.
Path::Nearest scanNearest(const std::vector<Vec2>& v, const Vec2& p) {
  Path::Nearest best;
  best.distance = INFINITY;
  double s = 0;
  for (size_t i = 0; i + 1 < v.size(); ++i) {
    const Vec2 a = v[i], ab = v[i + 1] - a;
    const double len2 = ab.squaredNorm();
    const double u = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
    const Vec2 q = a + u * ab;
    const double dist = (p - q).norm();
    if (dist < best.distance) {
      best.distance = dist;
      best.point = q;
      best.s = s + u * std::sqrt(len2);
      best.segment = static_cast<int>(i);
    }
    s += std::sqrt(len2);
  }
  return best;
}

TEST(SameResults, NearestByBoxTreeEqualsTheScan) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int vertices : {2, 3, 9, 10, 17, 100, 1000}) {
    std::vector<Vec2> v;
    for (int k = 0; k < vertices; ++k) {
      // A wave (ties between its mirror points), or random points (crossings).
      v.push_back(vertices == 100 ? Vec2(unit(rng), unit(rng))
                                  : Vec2(0.01 * k, 0.2 * std::sin(0.3 * k)));
    }
    const Path path = Path::polyline(v);
    for (int q = 0; q < 400; ++q) {
      // The vertices themselves (ties between neighbouring segments), then random points.
      const Vec2 p = q < 20 ? v[static_cast<size_t>(q) % v.size()] : Vec2(unit(rng), unit(rng));
      const Path::Nearest want = scanNearest(v, p);
      // Unseeded, and seeded by the answers for points elsewhere along the path.
      for (double seed :
           {-1.0, 0.0, path.length() / 2, path.length(), path.length() * (q % 7) / 7}) {
        const Path::Nearest got =
            seed < 0 ? path.nearest(p) : path.nearest(p, path.nearest(path.pointAt(seed)));
        ASSERT_EQ(got.distance, want.distance) << vertices << " vertices, query " << q;
        ASSERT_EQ(got.point, want.point) << vertices << " vertices, query " << q;
        ASSERT_EQ(got.segment, want.segment) << vertices << " vertices, query " << q;
        // The arc length is the path's own cumulative sum: equal to the scan's to rounding.
        ASSERT_NEAR(got.s, want.s, 1e-12) << vertices << " vertices, query " << q;
      }
    }
  }
}

// The geometric error's sequence: each sample's nearest point searched from the previous answer,
// on dense waves (segments much shorter than the distance to the path, so that the search climbs)
// with the samples off the path on both sides, and back and forth.
TEST(SameResults, NearestSeededByThePreviousAnswerEqualsTheScan) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> offset(-0.003, 0.003);  // [m]
  for (int vertices : {10, 1000, 10000}) {
    std::vector<Vec2> v;
    for (int k = 0; k < vertices; ++k) {
      const double u = static_cast<double>(k) / (vertices - 1);
      v.push_back({0.45 + 0.02 * std::sin(40 * kPi * u), 0.25 - 0.5 * u});
    }
    const Path path = Path::polyline(v);
    Path::Nearest previous;
    for (int q = 0; q < 3000; ++q) {
      // Forward along the path, then back over its second half.
      const double s = path.length() * (q < 2000 ? q / 2000.0 : 1 - (q - 2000) / 2000.0);
      const Vec2 p = path.pointAt(s) + Vec2(offset(rng), offset(rng));
      const Path::Nearest want = scanNearest(v, p);
      const Path::Nearest got = path.nearest(p, previous);
      ASSERT_EQ(got.distance, want.distance) << vertices << " vertices, query " << q;
      ASSERT_EQ(got.point, want.point) << vertices << " vertices, query " << q;
      ASSERT_EQ(got.segment, want.segment) << vertices << " vertices, query " << q;
      ASSERT_NEAR(got.s, want.s, 1e-12) << vertices << " vertices, query " << q;
      previous = got;
    }
  }
}

// pointAt with a cursor walks from the last lookup's segment: the same points as the binary
// search, for arc lengths forward, backward, jumping, on the vertices and beyond both ends.
TEST(SameResults, PointAtWithACursorEqualsTheSearch) {
  std::vector<Vec2> v;
  for (int k = 0; k < 500; ++k) v.push_back({0.001 * k, 0.01 * std::sin(0.7 * k)});
  const Path path = Path::polyline(v);
  std::vector<double> arcLengths = {-1, 0, path.length(), 2 * path.length(), 0};
  for (const double s : path.vertexArcLengths()) arcLengths.push_back(s);
  for (int k = 0; k <= 3000; ++k) arcLengths.push_back(path.length() * (1 - k / 3000.0));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> anywhere(-0.1, path.length() + 0.1);
  for (int k = 0; k < 300; ++k) arcLengths.push_back(anywhere(rng));
  std::size_t cursor = 0;
  for (size_t i = 0; i < arcLengths.size(); ++i)
    ASSERT_EQ(path.pointAt(arcLengths[i], cursor), path.pointAt(arcLengths[i])) << "lookup " << i;
}

}  // namespace
}  // namespace trajlab
