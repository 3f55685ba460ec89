#include "joint_path/joint_path.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace trajlab {

namespace {

// Halvings of one walking step before a joint jump counts as a discontinuity (the path passing
// the base, where θ1 is undefined).
constexpr int kMaxHalvings = 24;
// Bisections that locate where the path leaves the reach or a limit between two samples.
constexpr int kBisections = 50;

std::string degText(double rad) {
  return fmt(radToDeg(rad)) + " deg";
}

}  // namespace

JointPath::JointPath(Path path, Scara robot) : path_(std::move(path)), robot_(std::move(robot)) {
  // Walk the path, θ1 unwrapped from sample to sample (the principal value at the start).
  const double length = path_.length();
  const int steps = std::max(512, static_cast<int>(std::ceil(length / kStep)));
  // IK at s; when the point there is beyond reach or the θ2 limit, the error names the first such
  // point after the last good sample, found by bisection.
  const auto solve = [&](double s, double near) {
    Joints q;
    std::string reason;
    if (robot_.branch(path_.pointAt(s), near, q, reason)) return q;
    if (s_.empty()) throw Error(where(s) + ": " + reason);
    double good = s_.back(), bad = s;
    for (int i = 0; i < kBisections && bad - good > 0; ++i) {
      const double mid = 0.5 * (good + bad);
      (robot_.branch(path_.pointAt(mid), near, q, reason) ? good : bad) = mid;
    }
    // What is left at the crossing: the annulus, or θ2's limit.
    const Vec2 p = path_.pointAt(bad);
    const double r = p.norm();
    const JointLimit& lim2 = robot_.params().limits[1];
    const std::string left = r > robot_.outerRadius() || r < robot_.innerRadius()
                                 ? "the reachable annulus " + fmt(robot_.innerRadius()) +
                                       " m ≤ r ≤ " + fmt(robot_.outerRadius()) + " m"
                                 : "the joint 2 limit [" + fmt(radToDeg(lim2.lo)) + ", " +
                                       fmt(radToDeg(lim2.hi)) + "] deg";
    throw Error(where(bad) + ": leaves " + left + " at point (" + fmt(p.x()) + ", " + fmt(p.y()) +
                ") m");
  };
  Joints q = solve(0, 0);
  s_.push_back(0);
  theta1_.push_back(q[0]);
  for (int k = 1; k <= steps; ++k) {
    const double target = length * k / steps;
    // Advance to the next grid point, halving the step while a joint moves too far over it.
    while (s_.back() < target) {
      double h = target - s_.back();
      Joints next = solve(s_.back() + h, q[0]);
      int halvings = 0;
      while ((next - q).cwiseAbs().maxCoeff() > kMaxJointStep && halvings < kMaxHalvings) {
        h /= 2;
        next = solve(s_.back() + h, q[0]);
        ++halvings;
      }
      if (halvings == kMaxHalvings && std::abs(next[0] - q[0]) > kPi / 4)
        throw Error(where(s_.back()) + ", point " + "(" + fmt(path_.pointAt(s_.back()).x()) + ", " +
                    fmt(path_.pointAt(s_.back()).y()) + ") m: θ1 jumps by " +
                    degText(next[0] - q[0]) +
                    " there (the path passes the base, where θ1 is undefined)");
      s_.push_back(halvings == 0 ? target : s_.back() + h);
      theta1_.push_back(next[0]);
      q = next;
    }
  }

  // The start turn: every turn k with lo ≤ min + 2πk and max + 2πk ≤ hi keeps θ1 within its
  // limit; take the one whose start is closest to 0.
  const auto [lowest, highest] = std::minmax_element(theta1_.begin(), theta1_.end());
  const JointLimit& lim = robot_.params().limits[0];
  const double turn = 2 * kPi;
  const double kLow = std::ceil((lim.lo - *lowest) / turn);
  const double kHigh = std::floor((lim.hi - *highest) / turn);
  double k = std::clamp(std::round(-theta1_.front() / turn), kLow, kHigh);
  if (kLow > kHigh) {
    // None does: report where θ1 leaves the limit, starting on the turn closest to 0 that puts
    // the start within the limit.
    const double startLow = std::ceil((lim.lo - theta1_.front()) / turn);
    const double startHigh = std::floor((lim.hi - theta1_.front()) / turn);
    k = std::clamp(std::round(-theta1_.front() / turn), startLow, startHigh);
    const auto outside = [&](double theta1) { return theta1 < lim.lo || theta1 > lim.hi; };
    for (size_t i = 0; i < s_.size(); ++i) {
      if (!outside(theta1_[i] + k * turn)) continue;
      // Locate the crossing between the samples before and at i.
      double good = i > 0 ? s_[i - 1] : s_[0], bad = s_[i];
      double theta1 = theta1_[i] + k * turn;
      for (int b = 0; b < kBisections && i > 0 && bad - good > 0; ++b) {
        const double mid = 0.5 * (good + bad);
        Joints q;
        std::string unused;
        robot_.branch(path_.pointAt(mid), theta1Guess(mid) + k * turn, q, unused);
        if (outside(q[0])) {
          bad = mid;
          theta1 = q[0];
        } else {
          good = mid;
        }
      }
      const Vec2 p = path_.pointAt(bad);
      throw Error(where(bad) + ": θ1 leaves the joint 1 limit [" + fmt(radToDeg(lim.lo)) + ", " +
                  fmt(radToDeg(lim.hi)) + "] deg at point (" + fmt(p.x()) + ", " + fmt(p.y()) +
                  ") m, crossing " + degText(theta1 > lim.hi ? lim.hi : lim.lo) +
                  "; θ1 follows the path continuously (from " +
                  degText(theta1_.front() + k * turn) + " at its start, sweeping " +
                  degText(*highest - *lowest) + ") and no whole turn keeps it within the limit");
    }
  }
  for (double& theta1 : theta1_) theta1 += k * turn;
  theta1Min_ = *lowest + k * turn;
  theta1Max_ = *highest + k * turn;
}

std::string JointPath::where(double s) const {
  return "path at s = " + fmt(s) + " m of " + fmt(path_.length()) + " m";
}

double JointPath::theta1Guess(double s) const {
  std::size_t cursor = 0;
  return theta1Near(s, cursor);
}

double JointPath::theta1Near(double s, std::size_t& cursor) const {
  // From the cursor's interval to the one holding s: a few steps for a sequence of nearby s,
  // a binary search for a jump.
  constexpr int kWalk = 32;
  const std::size_t last = s_.size() - 2;  // the last interval [s_[last], s_[last + 1]]
  std::size_t i = std::min(cursor, last);
  int steps = 0;
  while (i < last && s >= s_[i + 1] && steps < kWalk) ++i, ++steps;
  while (i > 0 && s < s_[i] && steps < kWalk) --i, ++steps;
  if (steps == kWalk) {
    const auto it = std::upper_bound(s_.begin(), s_.end(), s);
    i = std::min(last, static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - s_.begin() - 1, 0)));
  }
  cursor = i;
  const double u = std::clamp((s - s_[i]) / (s_[i + 1] - s_[i]), 0.0, 1.0);
  return theta1_[i] + u * (theta1_[i + 1] - theta1_[i]);
}

Joints JointPath::at(double s) const {
  std::size_t cursor = 0;
  s = std::clamp(s, 0.0, path_.length());
  return at(s, path_.pointAt(s), cursor);
}

Joints JointPath::at(double s, const Vec2& point, std::size_t& cursor) const {
  Joints q;
  std::string reason;
  if (!robot_.branch(point, theta1Near(s, cursor), q, reason))
    throw Error(where(s) + ": " + reason);
  reason = robot_.theta1LimitReason(point, q[0]);
  if (!reason.empty()) throw Error(where(s) + ": " + reason);
  return q;
}

}  // namespace trajlab
