#pragma once
// The polynomial shapes of one knot segment, from their end conditions, for one joint. Every shape
// is returned as coefficients in local time τ ∈ [0, T] (coefficient k in rad/s^k), so that
// f(0) = p0 and f(T) = p1 up to rounding. Each one was derived from its boundary conditions
// (paper-notes "Building blocks"): writing u = τ/T, the paper's C_k equals c_k·T^k.
//
// The shapes take the segment's slope m = Δ/T [rad/s] and the powers inv[k] = 1/T^k [1/s^k]
// (inversePowers), computed once per segment and shared by the joints, so that no shape divides.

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

// Hermite cubic (eqs. 7–9): f(0) = p0, f'(0) = v0, f(T) = p0 + Δ, f'(T) = v1. With d_k = v_k − m:
// c2·T = 3m − 2v0 − v1 = (m − v0) − (d0 + d1), c3·T² = d0 + d1. Needs inv[1], inv[2].
template <class T, size_t K>
Coefficients<T> hermiteCubic(T p0, T m, T v0, T v1, const std::array<T, K>& inv) {
  const T d0 = v0 - m, d1 = v1 - m, sum = d0 + d1;
  return {p0, v0, ((m - v0) - sum) * inv[1], sum * inv[2], T(0), T(0)};
}

// Quartic: f(0) = p0, f'(0) = v0, f''(0) = a0, f(T) = p0 + Δ, f'(T) = v1; duration T [s]. In u:
// C3 + C4 = R and 3C3 + 4C4 = S with R = Δ − T·v0 − T²a0/2, S = T(v1 − v0) − T²a0, so
// C3 = 4R − S, C4 = S − 3R. Needs inv[2], inv[3].
template <class T, size_t K>
Coefficients<T> quarticFromStartAcceleration(T duration, T p0, T m, T v0, T a0, T v1,
                                             const std::array<T, K>& inv) {
  const T half = a0 * T(0.5);
  const T r = m - v0 - half * duration;  // R / T
  const T s = v1 - v0 - a0 * duration;   // S / T
  return {p0, v0, half, (T(4) * r - s) * inv[2], (s - T(3) * r) * inv[3], T(0)};
}

// Start acceleration [rad/s²] of the quartic through p0, v0, p1, v1 that ends at acceleration a1:
// a quartic's end acceleration is a1 = a0 − 12Δ/T² + 6(v0 + v1)/T. Needs inv[1].
template <class T, size_t K>
T quarticStartAcceleration(T m, T v0, T v1, T a1, const std::array<T, K>& inv) {
  return a1 + T(6) * (m + m - v0 - v1) * inv[1];
}

// Quintic: position, velocity and acceleration given at both ends; duration T [s]. Needs inv[2…4].
template <class T, size_t K>
Coefficients<T> quintic(T duration, T p0, T m, T v0, T a0, T v1, T a1,
                        const std::array<T, K>& inv) {
  const T a0h = T(1.5) * a0;  // 3a0/2
  return {p0,
          v0,
          a0 * T(0.5),
          (T(10) * m - T(4) * v1 - T(6) * v0 - (a0h - T(0.5) * a1) * duration) * inv[2],
          (T(8) * v0 + T(7) * v1 - T(15) * m + (a0h - a1) * duration) * inv[3],
          (T(6) * m - T(3) * (v0 + v1) + (a1 - a0) * duration * T(0.5)) * inv[4]};
}

}  // namespace trajlab
