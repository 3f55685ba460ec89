#include "metrics/piece_derivative.h"

#include <algorithm>

#include "metrics/poly_extremes.h"

namespace trajlab {

PieceDerivative pieceDerivative(const Piece<double>& piece, int joint, int order) {
  PieceDerivative d;
  d.degree = std::max(0, piece.degree - order);
  for (int k = order; k <= piece.degree; ++k) {
    double factor = 1;
    for (int m = 0; m < order; ++m) factor *= k - m;
    d.c[k - order] = factor * piece.c[joint][k];
  }
  return d;
}

double pieceMaxAbs(const Piece<double>& piece, int joint, int order) {
  const PieceDerivative d = pieceDerivative(piece, joint, order);
  return maxAbsOnInterval(d.c.data(), d.degree, piece.duration);
}

}  // namespace trajlab
