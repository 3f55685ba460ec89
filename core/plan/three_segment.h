#pragma once
// The 3-5-3 block (section 2.3) for one joint. Fourteen conditions: the six knot positions,
// velocity and acceleration at both block ends (the accelerations are 0 in every TrajLab reading),
// and velocity and acceleration continuity at the two interior knots. (4-3-4 is a velocity block:
// velocity_block.h with the kinds quartic, cubic, quartic.)

#include <array>
#include <span>

#include "plan/hermite.h"
#include "plan/segment.h"

namespace trajlab {

template <class T>
using BlockPolynomials = std::array<Coefficients<T>, 3>;

// Each cubic is fixed by its three outer conditions and its inner position; the quintic joins
// their inner states. First cubic p0 + v0·τ + c3·τ³, c3 = (m − v0)/T²; last cubic, written about
// its end, p3 + v3·σ + d·σ³ with σ = τ − T, d = (m − v3)/T². knots: the block's four knots as held;
// invA, invB, invC: 1/T^k of the three segments (inversePowers); v0, v3 [rad/s] the block-end
// velocities of joint j.
template <class T>
BlockPolynomials<T> threeFiveThree(std::span<const HeldKnot<T>> knots, const std::array<T, 3>& invA,
                                   const std::array<T, 5>& invB, const std::array<T, 3>& invC,
                                   int j, T v0, T v3) {
  const Segment<T>&a = knots[1].in, &b = knots[2].in, &c = knots[3].in;
  // First cubic and its end state at knot 1.
  const T e0 = a.slope[j] - v0;
  const T c3 = e0 * invA[2];
  const T v1 = v0 + T(3) * e0, a1 = T(6) * e0 * invA[1];
  // Last cubic and its start state at knot 2.
  const T e3 = c.slope[j] - v3;
  const T d = e3 * invC[2];
  const T v2 = v3 + T(3) * e3, a2 = T(-6) * e3 * invC[1];
  return {Coefficients<T>{knots[0].knot.q[j], v0, T(0), c3, T(0), T(0)},
          quintic(b.duration, knots[1].knot.q[j], b.slope[j], v1, a1, v2, a2, invB),
          Coefficients<T>{knots[2].knot.q[j], v2, a2 * T(0.5), d, T(0), T(0)}};
}

}  // namespace trajlab
