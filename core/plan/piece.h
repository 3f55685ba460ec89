#pragma once
// A finished polynomial piece of a joint trajectory: the unit a planner emits and an evaluator
// reads. Coefficients are in local time τ = t − t0 ∈ [0, duration], so derivatives are exact.

#include <array>

#include "plan/joint_knot.h"

namespace trajlab {

constexpr int kMaxDegree = 5;  // quintic is the highest degree any planner uses

template <class T>
struct Piece {
  T t0{};          // start time [s]
  T duration{};    // length of the piece [s], > 0
  int degree = 0;  // highest power of τ with a (possibly) non-zero coefficient, 0…kMaxDegree
  // c[j][k]: coefficient of τ^k for joint j [rad/s^k]; entries above `degree` are zero.
  std::array<std::array<T, kMaxDegree + 1>, kJoints> c{};
  int segment = 0;         // knot segment it belongs to: 0 for P0→P1, i−1 for P_{i−1}→P_i
  int block = 0;           // planning block it belongs to (0-based), for block shading
  bool endsAtKnot = true;  // false for the first two pieces of an LSPB segment (blend breaks)
};

}  // namespace trajlab
