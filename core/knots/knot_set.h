#pragma once
// The knots of a scenario: where they are on the path, when the tool passes them, and the joint
// values there. The input of every planner and the reference of the path-error metrics.

#include <vector>

#include "common/vec2.h"
#include "knots/knot_spec.h"

namespace trajlab {

class JointPath;
class Path;
class Scara;

struct KnotSet {
  std::vector<double> arcLength;  // s_k along the path [m], s_0 = 0, s_n = path length
  std::vector<double> time;       // t_k [s], t_0 = 0
  std::vector<Vec2> point;        // P_k on the path
  std::vector<Joints> q;          // IK of P_k on the robot's elbow branch, θ1 unwrapped [rad]

  int segments() const { return static_cast<int>(time.size()) - 1; }  // n
  double duration() const { return time.back() - time.front(); }      // [s]
  double segmentLength(int i) const {
    return arcLength[i + 1] - arcLength[i];
  }                                                                      // segment i (0-based) [m]
  double segmentDuration(int i) const { return time[i + 1] - time[i]; }  // [s]

  // The time-synchronous desired motion (the paper's reference): arc length piecewise linear in
  // time through the knot times; t is clamped to [t_0, t_n].
  double desiredArcLength(double t) const;
};

// The desired arc length [m] at t [s] between two knots (t0, s0) and (t1, s1), t0 ≤ t ≤ t1: linear
// in time. The one formula of the time-synchronous reference (KnotSet, DesiredCursor).
inline double arcLengthBetween(double t0, double t1, double s0, double s1, double t) {
  const double u = (t - t0) / (t1 - t0);
  return s0 + u * (s1 - s0);
}

// Arc lengths of the knots on `path` under `spec` (n + 1 values from 0 to the length).
// Throws Error naming the key, the value and the rule. (KnotStream::arcLength, collected.)
std::vector<double> knotArcLengths(const Path& path, const KnotSpec& spec);

// Knots, times and joint values; every knot is checked against the workspace (Error names the
// knot). A KnotStream, collected.
KnotSet buildKnots(const Path& path, const KnotSpec& spec, const TimingSpec& timing,
                   const Scara& robot);
KnotSet buildKnots(const JointPath& jointPath, const KnotSpec& spec, const TimingSpec& timing);

}  // namespace trajlab
