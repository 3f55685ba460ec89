#pragma once
// Exact evaluation of a piece: position and its first three derivatives per joint at local time τ,
// by Horner's rule carried through the derivatives (synthetic division).

#include <array>

#include "plan/piece.h"

namespace trajlab {

template <class T>
struct PieceValue {
  std::array<T, kJoints> q{};     // [rad]
  std::array<T, kJoints> dq{};    // [rad/s]
  std::array<T, kJoints> ddq{};   // [rad/s²]
  std::array<T, kJoints> dddq{};  // [rad/s³]
};

// tau: local time [s], normally in [0, piece.duration]. Derivatives: how many derivatives to
// compute (0 … 3, e.g. 0 for positions only, as a servo loop needs); the others stay zero.
template <class T, int Derivatives = 3>
PieceValue<T> evaluatePiece(const Piece<T>& piece, T tau) {
  static_assert(Derivatives >= 0 && Derivatives <= 3, "derivatives 0 … 3");
  PieceValue<T> value;
  // p_k[j] are the Taylor coefficients f_j^(k)(τ)/k! being accumulated; the joints' chains are
  // independent, so they advance side by side (the processor overlaps them).
  std::array<T, kJoints> p0, p1{}, p2{}, p3{};
  for (int j = 0; j < kJoints; ++j) p0[j] = piece.c[j][piece.degree];
  for (int k = piece.degree - 1; k >= 0; --k) {
    for (int j = 0; j < kJoints; ++j) {
      if constexpr (Derivatives >= 3) p3[j] = p3[j] * tau + p2[j];
      if constexpr (Derivatives >= 2) p2[j] = p2[j] * tau + p1[j];
      if constexpr (Derivatives >= 1) p1[j] = p1[j] * tau + p0[j];
      p0[j] = p0[j] * tau + piece.c[j][k];
    }
  }
  for (int j = 0; j < kJoints; ++j) {
    value.q[j] = p0[j];
    if constexpr (Derivatives >= 1) value.dq[j] = p1[j];
    if constexpr (Derivatives >= 2) value.ddq[j] = T(2) * p2[j];
    if constexpr (Derivatives >= 3) value.dddq[j] = T(6) * p3[j];
  }
  return value;
}

}  // namespace trajlab
