#pragma once
// The polynomial shapes of one knot segment, from their end conditions, for one joint. Every shape
// is returned as coefficients in local time τ ∈ [0, T] (coefficient k in rad/s^k), so that
// f(0) = p0 and f(T) = p1 exactly up to rounding. Each one was derived from its boundary conditions
// (paper-notes "Building blocks"): writing u = τ/T, the paper's C_k equals c_k·T^k.

#include <array>

#include "plan/piece.h"

namespace trajlab {

template <class T>
using Coefficients = std::array<T, kMaxDegree + 1>;  // c_k of τ^k [rad/s^k]

// Straight line from p0 [rad] at slope m [rad/s].
template <class T>
Coefficients<T> linePolynomial(T p0, T m) {
  return {p0, m, T(0), T(0), T(0), T(0)};
}

// Hermite cubic (eqs. 7–9): f(0) = p0, f'(0) = v0, f(T) = p1, f'(T) = v1.
template <class T>
Coefficients<T> hermiteCubic(T duration, T p0, T v0, T p1, T v1) {
  const T m = (p1 - p0) / duration;
  return {p0, v0, (T(3) * m - T(2) * v0 - v1) / duration,
          (v0 + v1 - T(2) * m) / (duration * duration), T(0), T(0)};
}

// Quartic: f(0) = p0, f'(0) = v0, f''(0) = a0, f(T) = p1, f'(T) = v1. In u: C3 + C4 = R and
// 3C3 + 4C4 = S with R = Δ − T·v0 − T²a0/2, S = T(v1 − v0) − T²a0, so C3 = 4R − S, C4 = S − 3R.
template <class T>
Coefficients<T> quarticFromStartAcceleration(T duration, T p0, T v0, T a0, T p1, T v1) {
  const T m = (p1 - p0) / duration;
  const T r = m - v0 - a0 * duration / T(2);  // R / T
  const T s = v1 - v0 - a0 * duration;        // S / T
  const T t2 = duration * duration;
  return {p0, v0, a0 / T(2), (T(4) * r - s) / t2, (s - T(3) * r) / (t2 * duration), T(0)};
}

// Start acceleration [rad/s²] of the quartic through p0, v0, p1, v1 that ends at acceleration a1:
// a quartic's end acceleration is a1 = a0 − 12Δ/T² + 6(v0 + v1)/T.
template <class T>
T quarticStartAcceleration(T duration, T p0, T v0, T p1, T v1, T a1) {
  const T m = (p1 - p0) / duration;
  return a1 + T(6) * (T(2) * m - v0 - v1) / duration;
}

// Quintic: position, velocity and acceleration given at both ends.
template <class T>
Coefficients<T> quintic(T duration, T p0, T v0, T a0, T p1, T v1, T a1) {
  const T m = (p1 - p0) / duration;
  const T t2 = duration * duration;
  return {p0,
          v0,
          a0 / T(2),
          (T(20) * m - T(8) * v1 - T(12) * v0 - (T(3) * a0 - a1) * duration) / (T(2) * t2),
          (T(16) * v0 + T(14) * v1 - T(30) * m + (T(3) * a0 - T(2) * a1) * duration) /
              (T(2) * t2 * duration),
          (T(12) * m - T(6) * (v0 + v1) + (a1 - a0) * duration) / (T(2) * t2 * t2)};
}

}  // namespace trajlab
