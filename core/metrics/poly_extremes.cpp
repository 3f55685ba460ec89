#include "metrics/poly_extremes.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace trajlab {

namespace {

constexpr int kMaxDegree = 8;

// Bisection on [lo, hi] where p(lo) and p(hi) have opposite signs, down to adjacent doubles.
double bisect(const double* c, int degree, double lo, double hi, double plo) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    const double pm = polyValue(c, degree, mid);
    if (pm == 0) return mid;
    if ((pm < 0) == (plo < 0)) {
      lo = mid;
      plo = pm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double polyValue(const double* c, int degree, double tau) {
  double v = c[degree];
  for (int k = degree - 1; k >= 0; --k) v = v * tau + c[k];
  return v;
}

std::vector<double> polyRoots(const double* c, int degree, double a, double b) {
  // Trim zero leading coefficients: the true degree.
  while (degree > 0 && c[degree] == 0) --degree;
  std::vector<double> roots;
  if (degree == 0) return roots;  // a constant: no isolated roots (zero everywhere counts as none)
  if (degree == 1) {
    const double r = -c[0] / c[1];
    if (r >= a && r <= b) roots.push_back(r);
    return roots;
  }

  // Between consecutive critical points the polynomial is monotone: at most one root each.
  std::array<double, kMaxDegree> d{};
  for (int k = 1; k <= degree; ++k) d[k - 1] = k * c[k];
  std::vector<double> cuts = polyRoots(d.data(), degree - 1, a, b);
  cuts.insert(cuts.begin(), a);
  cuts.push_back(b);
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double lo = cuts[i], hi = cuts[i + 1];
    const double plo = polyValue(c, degree, lo), phi = polyValue(c, degree, hi);
    double root;
    if (plo == 0)
      root = lo;
    else if (phi == 0)
      root = hi;
    else if ((plo < 0) != (phi < 0))
      root = bisect(c, degree, lo, hi, plo);
    else
      continue;
    if (roots.empty() || root > roots.back()) roots.push_back(root);
  }
  return roots;
}

double maxAbsOnInterval(const double* c, int degree, double T) {
  double best = std::max(std::abs(polyValue(c, degree, 0)), std::abs(polyValue(c, degree, T)));
  if (degree < 2) return best;
  std::array<double, kMaxDegree> d{};
  for (int k = 1; k <= degree; ++k) d[k - 1] = k * c[k];
  for (double r : polyRoots(d.data(), degree - 1, 0, T))
    best = std::max(best, std::abs(polyValue(c, degree, r)));
  return best;
}

std::pair<double, double> rangeOnInterval(const double* c, int degree, double T) {
  const double a = polyValue(c, degree, 0), b = polyValue(c, degree, T);
  std::pair<double, double> range{std::min(a, b), std::max(a, b)};
  if (degree < 2) return range;
  std::array<double, kMaxDegree> d{};
  for (int k = 1; k <= degree; ++k) d[k - 1] = k * c[k];
  for (double r : polyRoots(d.data(), degree - 1, 0, T)) {
    const double v = polyValue(c, degree, r);
    range = {std::min(range.first, v), std::max(range.second, v)};
  }
  return range;
}

std::optional<double> firstAbove(const double* c, int degree, double T, double bound) {
  const auto above = [&](double tau) { return std::abs(polyValue(c, degree, tau)) > bound; };
  if (above(0)) return 0.0;
  // |p| crosses the bound only where p = ±bound: between consecutive crossings it stays on one
  // side, so a point inside each gap tells which.
  std::array<double, kMaxDegree + 1> shifted{};
  std::copy(c, c + degree + 1, shifted.begin());
  std::vector<double> cuts;
  for (double sign : {-1.0, 1.0}) {
    shifted[0] = c[0] + sign * bound;
    const std::vector<double> roots = polyRoots(shifted.data(), degree, 0, T);
    cuts.insert(cuts.end(), roots.begin(), roots.end());
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.push_back(T);
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
    if (cuts[i + 1] > cuts[i] && above(0.5 * (cuts[i] + cuts[i + 1]))) return cuts[i];
  return std::nullopt;
}

}  // namespace trajlab
