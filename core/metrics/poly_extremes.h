#pragma once
// Exact extremes of a polynomial on an interval: the largest |p(τ)| over τ ∈ [0, T] is at an end or
// at a root of p'. Roots are isolated between the critical points of the polynomial (where it is
// monotone) and refined by bisection to the last bit.

#include <vector>

namespace trajlab {

// p(τ) = Σ c[k] τ^k, Horner's rule.
double polyValue(const double* c, int degree, double tau);

// Real roots of p in [a, b], ascending (a double root is found once).
std::vector<double> polyRoots(const double* c, int degree, double a, double b);

// max |p(τ)| over τ ∈ [0, T].
double maxAbsOnInterval(const double* c, int degree, double T);

}  // namespace trajlab
