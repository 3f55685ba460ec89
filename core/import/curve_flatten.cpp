#include "import/curve_flatten.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace trajlab {
namespace {

// The distance of p from the segment a–b.
double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Halvings deeper than this are not tried: each halving shrinks a part's flatness fourfold, so
// that 40 of them reach 10⁻²⁴ of the curve's size, below any tolerance a double can tell.
constexpr int kMaxHalvings = 40;

}  // namespace

void flattenCubic(const Vec2& p0, const Vec2& p1, const Vec2& p2, const Vec2& p3, double tolerance,
                  std::size_t maxPoints, std::vector<Vec2>& out) {
  // Parts still to flatten, the next one on top (depth-first, so points come in curve order).
  struct Part {
    std::array<Vec2, 4> p;
    int depth;
  };
  std::vector<Part> stack{{{p0, p1, p2, p3}, 0}};
  while (!stack.empty()) {
    const Part part = stack.back();
    stack.pop_back();
    const auto& [a, b, c, d] = part.p;
    const double flatness = std::max(distanceToSegment(b, a, d), distanceToSegment(c, a, d));
    if (flatness <= tolerance || part.depth >= kMaxHalvings) {
      out.push_back(d);
      if (out.size() > maxPoints) return;
      continue;
    }
    // de Casteljau at t = 1/2: the second half is pushed first, so the first is flattened first.
    const Vec2 ab = (a + b) / 2, bc = (b + c) / 2, cd = (c + d) / 2;
    const Vec2 abc = (ab + bc) / 2, bcd = (bc + cd) / 2, mid = (abc + bcd) / 2;
    stack.push_back({{mid, bcd, cd, d}, part.depth + 1});
    stack.push_back({{a, ab, abc, mid}, part.depth + 1});
  }
}

void flattenQuadratic(const Vec2& p0, const Vec2& p1, const Vec2& p2, double tolerance,
                      std::size_t maxPoints, std::vector<Vec2>& out) {
  flattenCubic(p0, p0 + 2.0 / 3.0 * (p1 - p0), p2 + 2.0 / 3.0 * (p1 - p2), p2, tolerance, maxPoints,
               out);
}

double largestSingularValue(const Eigen::Matrix2d& m) {
  const double frobenius2 = m.squaredNorm(), det = m.determinant();
  const double root = std::sqrt(std::max(0.0, frobenius2 * frobenius2 - 4 * det * det));
  return std::sqrt((frobenius2 + root) / 2);
}

void flattenEllipticalArc(const Vec2& center, const Eigen::Matrix2d& axes, double theta0,
                          double sweep, const Vec2& end, double tolerance, std::size_t maxPoints,
                          std::vector<Vec2>& out) {
  const double sigma = largestSingularValue(axes);
  // Steps of at most a quarter turn (the bound holds for any step; this keeps the shape).
  double step = std::numbers::pi / 2;
  if (tolerance < sigma) step = std::min(step, 2 * std::acos(1 - tolerance / sigma));
  const double steps = std::max(1.0, std::ceil(std::abs(sweep) / step));
  if (steps > static_cast<double>(maxPoints - std::min(maxPoints, out.size()))) {
    out.resize(maxPoints + 1, end);  // more than the budget: the caller refuses the drawing
    return;
  }
  const int n = static_cast<int>(steps);
  for (int i = 1; i < n; ++i) {
    const double theta = theta0 + sweep * i / n;
    out.push_back(center + axes * Vec2(std::cos(theta), std::sin(theta)));
  }
  out.push_back(end);
}

}  // namespace trajlab
