#pragma once
// Knot velocities inside a planning block from acceleration continuity at its interior knots, for
// one joint. Each segment's end accelerations are affine in its end velocities, so continuity at
// the interior knots is a tridiagonal system in their velocities (the clamped spline for cubics).
// With a = 0 where a segment kind fixes an acceleration, in rad/s², m = Δ/T:
//   cubic          start 6m/T − (4v_s + 2v_e)/T      end −6m/T + (2v_s + 4v_e)/T
//   quartic, a_s=0                                   end −12m/T + 6(v_s + v_e)/T
//   quartic, a_e=0 start 12m/T − 6(v_s + v_e)/T
//   quadratic      start 2m/T − 2v_s/T  (no end velocity: the overlapped window's look-ahead part)
// Eq. 10 (3-3…3), eq. 14 (3-2(3)…3), the 4-3…4 start/end blocks, the 4-3-2(3)…4 start window and
// the 4-3-4 block are all this one system with different segment kinds.

#include <vector>

namespace trajlab {

enum class SegmentKind {
  Cubic,             // Hermite cubic through both end velocities
  QuarticRestStart,  // quartic with zero acceleration at its start (first segment of a block)
  QuarticRestEnd,    // quartic with zero acceleration at its end (last segment of a block)
  Quadratic,         // open-ended parabola; only as the last segment, never emitted
};

// Velocities [rad/s] at the knots 0…L of a block of L = kinds.size() segments with knot times t [s]
// and joint values q [rad]; v[0] = vStart and v[L] = vEnd are given (vEnd unused when the last
// segment is Quadratic).
template <class T>
std::vector<T> blockVelocities(const std::vector<T>& t, const std::vector<T>& q,
                               const std::vector<SegmentKind>& kinds, T vStart, T vEnd) {
  const int segments = static_cast<int>(kinds.size());
  std::vector<T> v(segments + 1, T(0));
  v[0] = vStart;
  v[segments] = vEnd;
  const int unknowns = segments - 1;
  if (unknowns == 0) return v;

  // Row r (knot r): sub·v[r−1] + diag·v[r] + sup·v[r+1] = rhs, acceleration left = right.
  std::vector<T> sub(unknowns), diag(unknowns), sup(unknowns), rhs(unknowns);
  for (int r = 1; r <= unknowns; ++r) {
    const T tl = t[r] - t[r - 1], tr = t[r + 1] - t[r];
    const T ml = (q[r] - q[r - 1]) / tl, mr = (q[r + 1] - q[r]) / tr;
    // Left segment's end acceleration: alphaL + betaL·v[r−1] + gammaL·v[r].
    const bool restStart = kinds[r - 1] == SegmentKind::QuarticRestStart;
    const T alphaL = (restStart ? T(-12) : T(-6)) * ml / tl;
    const T betaL = (restStart ? T(6) : T(2)) / tl;
    const T gammaL = (restStart ? T(6) : T(4)) / tl;
    // Right segment's start acceleration: alphaR + betaR·v[r] + gammaR·v[r+1].
    T alphaR = T(6) * mr / tr, betaR = T(-4) / tr, gammaR = T(-2) / tr;
    if (kinds[r] == SegmentKind::QuarticRestEnd) {
      alphaR = T(12) * mr / tr;
      betaR = T(-6) / tr;
      gammaR = T(-6) / tr;
    } else if (kinds[r] == SegmentKind::Quadratic) {
      alphaR = T(2) * mr / tr;
      betaR = T(-2) / tr;
      gammaR = T(0);
    }
    sub[r - 1] = betaL;
    diag[r - 1] = gammaL - betaR;
    sup[r - 1] = -gammaR;
    rhs[r - 1] = alphaR - alphaL;
  }
  // The given end velocities move to the right-hand side.
  rhs[0] = rhs[0] - sub[0] * v[0];
  if (kinds[segments - 1] != SegmentKind::Quadratic)
    rhs[unknowns - 1] = rhs[unknowns - 1] - sup[unknowns - 1] * v[segments];

  // Thomas algorithm: forward elimination, back substitution (diagonally dominant, no pivoting).
  for (int r = 1; r < unknowns; ++r) {
    const T w = sub[r] / diag[r - 1];
    diag[r] = diag[r] - w * sup[r - 1];
    rhs[r] = rhs[r] - w * rhs[r - 1];
  }
  v[unknowns] = rhs[unknowns - 1] / diag[unknowns - 1];
  for (int r = unknowns - 1; r >= 1; --r) v[r] = (rhs[r - 1] - sup[r - 1] * v[r + 1]) / diag[r - 1];
  return v;
}

}  // namespace trajlab
