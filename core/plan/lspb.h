#pragma once
// Linear segment with parabolic blends on one knot segment, for one joint (eqs. 15–17, read as in
// paper-notes): tf = T, 0 < tb ≤ tf/2, linear-part velocity V = [Δ − tb(v0 + v1)/2] / (tf − tb),
// blend accelerations (V − v0)/tb and (v1 − V)/tb. Each part in its own local time.

#include "plan/hermite.h"

namespace trajlab {

// What both joints share on one LSPB segment, computed once. The divisions by tf − tb and 2tb stay
// divisions per joint, not products with a shared reciprocal: with them the paper example's last
// sample is exactly at rest (a CLI test checks it bit for bit); a reciprocal leaves ~1e-17 rad/s.
template <class T>
struct LspbTiming {
  T tb{};          // blend time [s]
  T rest{};        // tf − tb, where the blend out starts [s]
  T linearTime{};  // tf − 2tb, the linear part's duration (0 for BBPB) [s]
  T halfBlend{};   // tb/2 [s]
  T twoTb{};       // 2tb [s]
};

// tf, tb [s].
template <class T>
LspbTiming<T> lspbTiming(T tf, T tb) {
  const T rest = tf - tb;
  return {tb, rest, rest - tb, tb * T(0.5), tb + tb};
}

// The three parts' coefficients, written in place: blendIn for 0 ≤ τ ≤ tb (from (p0, v0) to the
// linear-part velocity V), linear for 0 ≤ τ ≤ tf − 2tb (at V; unused when tb = tf/2, BBPB),
// blendOut for 0 ≤ τ ≤ tb (from V to (p1, v1)). p0, p1 [rad], delta = p1 − p0 [rad];
// v0, v1 [rad/s]. Returns V [rad/s].
template <class T>
T lspbParts(const LspbTiming<T>& timing, T p0, T delta, T v0, T p1, T v1, Coefficients<T>& blendIn,
            Coefficients<T>& linear, Coefficients<T>& blendOut) {
  const T V = (delta - (v0 + v1) * timing.halfBlend) / timing.rest;
  blendIn = {p0, v0, (V - v0) / timing.twoTb, T(0), T(0), T(0)};
  linear = linePolynomial(p0 + (v0 + V) * timing.halfBlend, V);
  blendOut = {p1 - (v1 + V) * timing.halfBlend, V, (v1 - V) / timing.twoTb, T(0), T(0), T(0)};
  return V;
}

}  // namespace trajlab
