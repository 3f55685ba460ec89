// The faster code paths give the results of the plain ones: the nearest path point by the box tree
// (with or without a starting point) is the one a scan of every segment finds, bit for bit.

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
      for (double seed : {0.0, path.length() / 2, path.length(), path.length() * (q % 7) / 7}) {
        const Path::Nearest got = seed == 0.0 ? path.nearest(p) : path.nearest(p, seed);
        ASSERT_EQ(got.distance, want.distance) << vertices << " vertices, query " << q;
        ASSERT_EQ(got.point, want.point) << vertices << " vertices, query " << q;
        // The arc length is the path's own cumulative sum: equal to the scan's to rounding.
        ASSERT_NEAR(got.s, want.s, 1e-12) << vertices << " vertices, query " << q;
      }
    }
  }
}

}  // namespace
}  // namespace trajlab
