#include "plan/blend_alpha.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/error.h"

namespace trajlab {

void throwAlphaTooSmall(double alpha, double tf, std::array<double, kJoints> delta,
                        std::array<double, kJoints> w, std::string_view segment) {
  // Larger joint blend acceleration at blend time tb.
  auto peak = [&](double tb) {
    double largest = 0;
    for (int j = 0; j < kJoints; ++j)
      largest = std::max(largest, std::abs(delta[j] - tb * w[j]) / (tb * (tf - tb)));
    return largest;
  };
  // Its minimum over (0, tf/2] lies at tf/2, at a stationary point of one joint's
  // A_j (w·tb² − 2Δ·tb + Δ·tf = 0) or where the two joints' magnitudes cross (linear in tb).
  const double half = tf / 2;
  std::vector<double> candidates = {half};
  for (int j = 0; j < kJoints; ++j) {
    const double disc = delta[j] * delta[j] - w[j] * delta[j] * tf;
    if (w[j] != 0 && disc >= 0) {
      candidates.push_back((delta[j] + std::sqrt(disc)) / w[j]);
      candidates.push_back((delta[j] - std::sqrt(disc)) / w[j]);
    }
  }
  for (int sign = -1; sign <= 1; sign += 2) {
    const double dw = w[0] - sign * w[1];
    if (dw != 0) candidates.push_back((delta[0] - sign * delta[1]) / dw);
  }
  double least = std::numeric_limits<double>::infinity();
  for (double tb : candidates)
    if (tb > 0 && tb <= half) least = std::min(least, peak(tb));
  throw Error("planner.alpha = " + fmtBeside(alpha, least) + " is too small for the " +
              std::string(segment) + " segment: blends of at most tf/2 = " + fmt(half) +
              " s need at least " + fmtBeside(least, alpha) + " [rad/s^2]");
}

}  // namespace trajlab
