#pragma once
// Knot velocities inside a planning block from acceleration continuity at its interior knots, both
// joints at once. Each segment's end accelerations are affine in its end velocities, so continuity
// at the interior knots is a tridiagonal system in their velocities (the clamped spline for
// cubics). With a = 0 where a segment kind fixes an acceleration, in rad/s², m = Δ/T:
//   cubic          start 6m/T − (4v_s + 2v_e)/T      end −6m/T + (2v_s + 4v_e)/T
//   quartic, a_s=0                                   end −12m/T + 6(v_s + v_e)/T
//   quartic, a_e=0 start 12m/T − 6(v_s + v_e)/T
//   quadratic      start 2m/T − 2v_s/T  (no end velocity: the overlapped window's look-ahead part)
// Eq. 10 (3-3…3), eq. 14 (3-2(3)…3), the 4-3…4 start/end blocks, the 4-3-2(3)…4 start window and
// the 4-3-4 block are all this one system with different segment kinds.
//
// The matrix depends on the knot times only, so it is factorised once for both joints (one
// division per unknown); each joint then costs multiplications and additions only. The storage is
// kept from block to block: no allocation once the largest block has been seen.

#include <array>
#include <span>
#include <vector>

#include "plan/segment.h"

namespace trajlab {

enum class SegmentKind {
  Cubic,             // Hermite cubic through both end velocities
  QuarticRestStart,  // quartic with zero acceleration at its start (first segment of a block)
  QuarticRestEnd,    // quartic with zero acceleration at its end (last segment of a block)
  Quadratic,         // open-ended parabola; only as the last segment, never emitted
};

// The kinds of a block's segments: every segment a cubic but possibly the first and the last.
struct BlockShape {
  int segments = 1;                        // L ≥ 1
  SegmentKind first = SegmentKind::Cubic;  // segment 0 (L = 1: `last` decides)
  SegmentKind last = SegmentKind::Cubic;   // segment L − 1
  SegmentKind kind(int i) const {
    return i == segments - 1 ? last : i == 0 ? first : SegmentKind::Cubic;
  }
};

template <class T>
class VelocityBlock {
 public:
  using Values = std::array<T, kJoints>;  // one value per joint

  // knots: the block's knots P_0 … P_L as held (entry i ≥ 1 carries segment i); vStart, vEnd
  // [rad/s] the given end velocities (vEnd unused when the last segment is Quadratic).
  void solve(std::span<const HeldKnot<T>> knots, const BlockShape& shape, const Values& vStart,
             const Values& vEnd);
  // Velocity [rad/s] of joint j at the block's knot i (0 … L) of the last solve().
  T velocity(int j, int i) const { return v_[j][i]; }

 private:
  // Acceleration at a segment end as (1/T)·(a·m ∓ b·v_near ∓ g·v_far), the signs arranged so
  // that a, b, g are the positive constants of the row (table above).
  struct Row {
    T a, b, g;
  };
  static Row leftEnd(SegmentKind kind);     // the segment before the knot, at its end
  static Row rightStart(SegmentKind kind);  // the segment after the knot, at its start

  std::vector<T> sub_, diag_, sup_, inverseDiag_;  // the factorised matrix, times only
  std::vector<T> rowLeft_, rowRight_;              // a/T of the two segments of each row
  std::array<std::vector<T>, kJoints> rhs_, v_;    // per joint
};

template <class T>
auto VelocityBlock<T>::leftEnd(SegmentKind kind) -> Row {
  if (kind == SegmentKind::QuarticRestStart) return {T(12), T(6), T(6)};
  return {T(6), T(2), T(4)};
}

template <class T>
auto VelocityBlock<T>::rightStart(SegmentKind kind) -> Row {
  if (kind == SegmentKind::QuarticRestEnd) return {T(12), T(6), T(6)};
  if (kind == SegmentKind::Quadratic) return {T(2), T(2), T(0)};
  return {T(6), T(4), T(2)};
}

template <class T>
void VelocityBlock<T>::solve(std::span<const HeldKnot<T>> knots, const BlockShape& shape,
                             const Values& vStart, const Values& vEnd) {
  const int segments = shape.segments, unknowns = segments - 1;
  for (int j = 0; j < kJoints; ++j) {
    v_[j].resize(segments + 1);
    v_[j][0] = vStart[j];
    v_[j][segments] = vEnd[j];
  }
  if (unknowns == 0) return;

  // Row r (knot r): sub·v[r−1] + diag·v[r] + sup·v[r+1] = rhs, acceleration left = right.
  sub_.resize(unknowns), diag_.resize(unknowns), sup_.resize(unknowns);
  inverseDiag_.resize(unknowns), rowLeft_.resize(unknowns), rowRight_.resize(unknowns);
  for (int r = 1; r <= unknowns; ++r) {
    const T il = knots[r].in.inverse, ir = knots[r + 1].in.inverse;
    const Row left = leftEnd(shape.kind(r - 1)), right = rightStart(shape.kind(r));
    sub_[r - 1] = left.b * il;
    diag_[r - 1] = left.g * il + right.b * ir;
    sup_[r - 1] = right.g * ir;
    rowLeft_[r - 1] = left.a * il;
    rowRight_[r - 1] = right.a * ir;
  }
  // Thomas algorithm, forward elimination of the matrix (sub_ becomes the multipliers).
  inverseDiag_[0] = T(1) / diag_[0];
  for (int r = 1; r < unknowns; ++r) {
    sub_[r] = sub_[r] * inverseDiag_[r - 1];
    diag_[r] = diag_[r] - sub_[r] * sup_[r - 1];
    inverseDiag_[r] = T(1) / diag_[r];
  }
  // Per joint: right-hand side with the given end velocities, elimination, back substitution.
  const bool openEnd = shape.last == SegmentKind::Quadratic;
  for (int j = 0; j < kJoints; ++j) {
    std::vector<T>& rhs = rhs_[j];
    std::vector<T>& v = v_[j];
    rhs.resize(unknowns);
    for (int r = 1; r <= unknowns; ++r)
      rhs[r - 1] =
          rowLeft_[r - 1] * knots[r].in.slope[j] + rowRight_[r - 1] * knots[r + 1].in.slope[j];
    rhs[0] = rhs[0] - sub_[0] * v[0];
    if (!openEnd) rhs[unknowns - 1] = rhs[unknowns - 1] - sup_[unknowns - 1] * v[segments];
    for (int r = 1; r < unknowns; ++r) rhs[r] = rhs[r] - sub_[r] * rhs[r - 1];
    v[unknowns] = rhs[unknowns - 1] * inverseDiag_[unknowns - 1];
    for (int r = unknowns - 1; r >= 1; --r)
      v[r] = (rhs[r - 1] - sup_[r - 1] * v[r + 1]) * inverseDiag_[r - 1];
  }
}

}  // namespace trajlab
