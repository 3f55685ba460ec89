#pragma once
// The blend time of an LSPB end segment (the mixed methods' start from rest or stop at rest) for a
// given start/stop acceleration α (paper section 3.2: α = |V/tb|).
//
// With the segment at rest at one end, joint j's blend acceleration has magnitude
//   A_j(tb) = |Δ_j − tb·w_j| / (tb(tf − tb)),   w_j = (v0 + v1)/2 [rad/s],
// which grows without bound as tb → 0. Both joints share tb, so that their pieces share break
// times, and the rule is: tb is the SMALLEST tb ∈ (0, tf/2] at which the larger joint
// acceleration max_j A_j(tb) has come down to α. A_j(tb) = α is the quadratic
//   α·tb² − (α·tf + σ·w_j)·tb + σ·Δ_j = 0,   σ = ±1,
// so tb is the smallest of its roots in (0, tf/2] at which the other joint's A_k ≤ α. When there
// is none, the larger joint acceleration stays above α for every tb ≤ tf/2 and Error names α and
// the least value it can take there.

#include <array>
#include <cmath>
#include <string_view>

#include "plan/joint_knot.h"

namespace trajlab {

// Throws the Error for an infeasible α; computes the least feasible value (in double).
[[noreturn]] void throwAlphaTooSmall(double alpha, double tf, std::array<double, kJoints> delta,
                                     std::array<double, kJoints> w, std::string_view segment);

// tf [s]; delta: Δ_j over the segment [rad]; w: (v0 + v1)/2 [rad/s]; alpha [rad/s²] > 0;
// segment: "first" or "last", for the message. Returns tb [s].
template <class T>
T blendTimeForAcceleration(T tf, const std::array<T, kJoints>& delta,
                           const std::array<T, kJoints>& w, T alpha, std::string_view segment) {
  using std::sqrt;
  const T half = tf / T(2);
  bool found = false;
  T best = half;
  // Every root of every joint's quadratic, for both signs σ.
  for (int j = 0; j < kJoints; ++j) {
    for (int sign = -1; sign <= 1; sign += 2) {
      const T sigma = T(sign);
      const T b = alpha * tf + sigma * w[j];
      const T disc = b * b - T(4) * alpha * sigma * delta[j];
      if (disc < T(0)) continue;
      // Stable roots: q/(2α) and 2σΔ/q with q = b ± sqrt(disc) away from cancellation.
      const T root = sqrt(disc);
      const T q = b < T(0) ? b - root : b + root;
      if (q == T(0)) continue;
      for (const T tb : {q / (T(2) * alpha), T(2) * sigma * delta[j] / q}) {
        if (!(T(0) < tb && tb <= half)) continue;
        if (found && !(tb < best)) continue;
        // The other joints must not need more than α at this tb.
        bool within = true;
        for (int k = 0; k < kJoints; ++k) {
          if (k == j) continue;
          const T num = delta[k] - tb * w[k];
          const T mag = num < T(0) ? -num : num;
          if (alpha * tb * (tf - tb) < mag) within = false;
        }
        if (!within) continue;
        best = tb;
        found = true;
      }
    }
  }
  if (!found) {
    std::array<double, kJoints> d{}, ww{};
    for (int j = 0; j < kJoints; ++j) {
      d[j] = static_cast<double>(delta[j]);
      ww[j] = static_cast<double>(w[j]);
    }
    throwAlphaTooSmall(static_cast<double>(alpha), static_cast<double>(tf), d, ww, segment);
  }
  return best;
}

}  // namespace trajlab
