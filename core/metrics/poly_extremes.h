#pragma once
// Exact extremes of a polynomial on an interval: the largest |p(τ)| over τ ∈ [0, T] is at an end or
// at a root of p'. Roots are isolated between the critical points of the polynomial (where it is
// monotone) and refined by bisection to the last bit.

#include <optional>
#include <utility>
#include <vector>

namespace trajlab {

// p(τ) = Σ c[k] τ^k, Horner's rule.
double polyValue(const double* c, int degree, double tau);

// Real roots of p in [a, b], ascending (a double root is found once).
std::vector<double> polyRoots(const double* c, int degree, double a, double b);

// max |p(τ)| over τ ∈ [0, T].
double maxAbsOnInterval(const double* c, int degree, double T);

// The least and the largest p(τ) over τ ∈ [0, T].
std::pair<double, double> rangeOnInterval(const double* c, int degree, double T);

// The first τ ∈ [0, T] after which |p| rises above `bound` (≥ 0): 0 when |p(0)| > bound, else
// the first root of p − bound or p + bound past which |p| > bound; none when |p| ≤ bound on all
// of [0, T] (touching it is not rising above it).
std::optional<double> firstAbove(const double* c, int degree, double T, double bound);

}  // namespace trajlab
