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
  for (int j = 0; j < kJoints; ++j) {
    const auto& c = piece.c[j];
    // p_k are the Taylor coefficients f^(k)(τ)/k! being accumulated.
    T p0 = c[piece.degree], p1 = T(0), p2 = T(0), p3 = T(0);
    for (int k = piece.degree - 1; k >= 0; --k) {
      if constexpr (Derivatives >= 3) p3 = p3 * tau + p2;
      if constexpr (Derivatives >= 2) p2 = p2 * tau + p1;
      if constexpr (Derivatives >= 1) p1 = p1 * tau + p0;
      p0 = p0 * tau + c[k];
    }
    value.q[j] = p0;
    if constexpr (Derivatives >= 1) value.dq[j] = p1;
    if constexpr (Derivatives >= 2) value.ddq[j] = T(2) * p2;
    if constexpr (Derivatives >= 3) value.dddq[j] = T(6) * p3;
  }
  return value;
}

}  // namespace trajlab
