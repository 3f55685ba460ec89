#pragma once
// The derivatives of a planner piece's joint polynomials, exact (coefficient arithmetic).

#include <array>

#include "plan/piece.h"

namespace trajlab {

// One joint's r-th derivative in the piece's local time τ: coefficients and degree.
struct PieceDerivative {
  std::array<double, kMaxDegree + 1> c{};
  int degree = 0;
};

PieceDerivative pieceDerivative(const Piece<double>& piece, int joint, int order);

// Largest |r-th derivative| of joint j over a piece, exact (ends and interior extremes).
double pieceMaxAbs(const Piece<double>& piece, int joint, int order);

}  // namespace trajlab
