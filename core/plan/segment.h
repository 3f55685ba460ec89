#pragma once
// A knot segment's time arithmetic, done once when its end knot arrives and shared by every use
// (knot velocities, the velocity system, the pieces) and by both joints.

#include <array>

#include "plan/joint_knot.h"

namespace trajlab {

template <class T>
struct Segment {
  T duration{};                    // T = t_k − t_{k−1} [s]
  T inverse{};                     // 1/T [1/s]
  std::array<T, kJoints> delta{};  // Δ_j = Θ_k − Θ_{k−1} [rad]
  std::array<T, kJoints> slope{};  // m_j = Δ_j/T [rad/s]
};

// The segment from knot a to knot b: 1 subtraction, 1 division, then 1 subtraction and
// 1 multiplication per joint.
template <class T>
Segment<T> segmentBetween(const JointKnot<T>& a, const JointKnot<T>& b) {
  Segment<T> s;
  s.duration = b.t - a.t;
  s.inverse = T(1) / s.duration;
  for (int j = 0; j < kJoints; ++j) {
    s.delta[j] = b.q[j] - a.q[j];
    s.slope[j] = s.delta[j] * s.inverse;
  }
  return s;
}

// A knot as the planner holds it: the knot and the segment that ends there (zero at P_0).
template <class T>
struct HeldKnot {
  JointKnot<T> knot;
  Segment<T> in;
};

// 1/T^k for k = 0 … K [1/s^k], from 1/T: K − 1 multiplications, once per segment.
template <int K, class T>
std::array<T, K + 1> inversePowers(T inverse) {
  std::array<T, K + 1> p;
  p[0] = T(1);
  p[1] = inverse;
  for (int k = 2; k <= K; ++k) p[k] = p[k - 1] * inverse;
  return p;
}

}  // namespace trajlab
