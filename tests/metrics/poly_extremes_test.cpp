// Exact polynomial extremes: the maxima of Table 2 are of the pieces, not of the samples.

#include <gtest/gtest.h>

#include <cmath>

#include "metrics/poly_extremes.h"

namespace trajlab {
namespace {

TEST(PolyExtremes, CubicInteriorExtremeIsFoundExactly) {
  const double p[] = {0, -1, 0, 1};  // τ³ − τ
  EXPECT_NEAR(maxAbsOnInterval(p, 3, 1.0), 2.0 / (3.0 * std::sqrt(3.0)), 1e-15);
  EXPECT_DOUBLE_EQ(maxAbsOnInterval(p, 3, 2.0), 6.0);  // at the end
}

TEST(PolyExtremes, RootsOfAQuinticAreIsolatedAndRefined) {
  // (τ − 0.1)(τ − 0.2)(τ − 0.5)(τ − 0.7)(τ − 0.9), expanded.
  const double r[] = {0.1, 0.2, 0.5, 0.7, 0.9};
  double c[6] = {1, 0, 0, 0, 0, 0};
  for (double root : r) {
    for (int k = 5; k >= 1; --k) c[k] = c[k - 1] - root * c[k];
    c[0] = -root * c[0];
  }
  const std::vector<double> roots = polyRoots(c, 5, 0, 1);
  ASSERT_EQ(roots.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(roots[i], r[i], 1e-14);
}

TEST(PolyExtremes, DoubleRootAndConstants) {
  const double square[] = {0.25, -1, 1};  // (τ − 0.5)²
  const auto roots = polyRoots(square, 2, 0, 1);
  ASSERT_EQ(roots.size(), 1u);
  EXPECT_DOUBLE_EQ(roots[0], 0.5);
  const double constant[] = {-3, 0, 0};
  EXPECT_DOUBLE_EQ(maxAbsOnInterval(constant, 2, 5), 3.0);
  EXPECT_TRUE(polyRoots(constant, 2, 0, 1).empty());
}

}  // namespace
}  // namespace trajlab
