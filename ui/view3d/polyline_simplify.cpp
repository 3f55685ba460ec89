#include "view3d/polyline_simplify.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace trajlab {

namespace {

// The distance of p from the segment a–b [m].
double distanceToSegment(const Point3& p, const Point3& a, const Point3& b) {
  double ab[3], ap[3], ab2 = 0, t = 0;
  for (int i = 0; i < 3; ++i) {
    ab[i] = b[i] - a[i];
    ap[i] = p[i] - a[i];
    ab2 += ab[i] * ab[i];
    t += ab[i] * ap[i];
  }
  t = ab2 > 0 ? std::clamp(t / ab2, 0.0, 1.0) : 0.0;
  double d2 = 0;
  for (int i = 0; i < 3; ++i) d2 += (ap[i] - t * ab[i]) * (ap[i] - t * ab[i]);
  return std::sqrt(d2);
}

}  // namespace

std::vector<Point3> simplifyPolyline(const std::vector<Point3>& points, double tolerance) {
  if (points.size() < 3) return points;
  // Douglas–Peucker without recursion: each span keeps its farthest point while that is beyond
  // the tolerance, and splits there.
  std::vector<bool> keep(points.size(), false);
  keep.front() = keep.back() = true;
  std::vector<std::pair<size_t, size_t>> spans{{0, points.size() - 1}};
  while (!spans.empty()) {
    const auto [first, last] = spans.back();
    spans.pop_back();
    size_t farthest = first;
    double most = tolerance;
    for (size_t i = first + 1; i < last; ++i)
      if (const double d = distanceToSegment(points[i], points[first], points[last]); d > most) {
        most = d;
        farthest = i;
      }
    if (farthest == first) continue;
    keep[farthest] = true;
    spans.push_back({first, farthest});
    spans.push_back({farthest, last});
  }
  std::vector<Point3> kept;
  for (size_t i = 0; i < points.size(); ++i)
    if (keep[i]) kept.push_back(points[i]);
  return kept;
}

}  // namespace trajlab
