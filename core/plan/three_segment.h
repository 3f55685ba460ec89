#pragma once
// Three-segment blocks (section 2.3) for one joint: 4-3-4 and 3-5-3. Fourteen conditions: the six
// knot positions, velocity and acceleration at both block ends (the accelerations are 0 in every
// TrajLab reading), and velocity and acceleration continuity at the two interior knots.

#include <array>

#include "plan/hermite.h"
#include "plan/velocity_block.h"

namespace trajlab {

template <class T>
using BlockPolynomials = std::array<Coefficients<T>, 3>;

// 4-3-4: the interior velocities from acceleration continuity (a 2×2 tridiagonal system), then
// quartic (a = 0 at the start), Hermite cubic, quartic (a = 0 at the end). t [s], q [rad] at the
// block's four knots; v0, v3 [rad/s] the block-end velocities.
template <class T>
BlockPolynomials<T> fourThreeFour(const std::vector<T>& t, const std::vector<T>& q, T v0, T v3) {
  const std::vector<T> v = blockVelocities<T>(
      t, q, {SegmentKind::QuarticRestStart, SegmentKind::Cubic, SegmentKind::QuarticRestEnd}, v0,
      v3);
  const T t0 = t[1] - t[0], t1 = t[2] - t[1], t2 = t[3] - t[2];
  const T a2 = quarticStartAcceleration(t2, q[2], v[2], q[3], v[3], T(0));
  return {quarticFromStartAcceleration(t0, q[0], v[0], T(0), q[1], v[1]),
          hermiteCubic(t1, q[1], v[1], q[2], v[2]),
          quarticFromStartAcceleration(t2, q[2], v[2], a2, q[3], v[3])};
}

// 3-5-3: each cubic is fixed by its three outer conditions and its inner position; the quintic
// joins their inner states. First cubic p0 + v0·τ + c3·τ³, c3 = (m − v0)/T²; last cubic, written
// about its end, p3 + v3·σ + d·σ³ with σ = τ − T, d = (m − v3)/T².
template <class T>
BlockPolynomials<T> threeFiveThree(const std::vector<T>& t, const std::vector<T>& q, T v0, T v3) {
  const T t0 = t[1] - t[0], t1 = t[2] - t[1], t2 = t[3] - t[2];
  // First cubic and its end state at knot 1.
  const T c3 = ((q[1] - q[0]) / t0 - v0) / (t0 * t0);
  const T v1 = v0 + T(3) * c3 * t0 * t0, a1 = T(6) * c3 * t0;
  // Last cubic and its start state at knot 2.
  const T d = ((q[3] - q[2]) / t2 - v3) / (t2 * t2);
  const T v2 = v3 + T(3) * d * t2 * t2, a2 = T(-6) * d * t2;
  return {Coefficients<T>{q[0], v0, T(0), c3, T(0), T(0)},
          quintic(t1, q[1], v1, a1, q[2], v2, a2),
          Coefficients<T>{q[2], v2, a2 / T(2), d, T(0), T(0)}};
}

}  // namespace trajlab
