#pragma once
// Linear segment with parabolic blends on one knot segment, for one joint (eqs. 15–17, read as in
// paper-notes): tf = T, 0 < tb ≤ tf/2, linear-part velocity V = [Δ − tb(v0 + v1)/2] / (tf − tb),
// blend accelerations (V − v0)/tb and (v1 − V)/tb. Each part in its own local time.

#include "plan/hermite.h"

namespace trajlab {

template <class T>
struct LspbParts {
  T linearVelocity{};        // V [rad/s]
  Coefficients<T> blendIn;   // 0 ≤ τ ≤ tb: from (p0, v0) to velocity V
  Coefficients<T> linear;    // 0 ≤ τ ≤ tf − 2tb: at velocity V (absent when tb = tf/2, BBPB)
  Coefficients<T> blendOut;  // 0 ≤ τ ≤ tb: from velocity V to (p1, v1)
};

// tf, tb [s]; p0, p1 [rad]; v0, v1 [rad/s].
template <class T>
LspbParts<T> lspbParts(T tf, T tb, T p0, T v0, T p1, T v1) {
  LspbParts<T> parts;
  const T V = (p1 - p0 - tb * (v0 + v1) / T(2)) / (tf - tb);
  parts.linearVelocity = V;
  parts.blendIn = {p0, v0, (V - v0) / (T(2) * tb), T(0), T(0), T(0)};
  parts.linear = linePolynomial(p0 + (v0 + V) * tb / T(2), V);
  parts.blendOut = {p1 - (v1 + V) * tb / T(2), V, (v1 - V) / (T(2) * tb), T(0), T(0), T(0)};
  return parts;
}

}  // namespace trajlab
