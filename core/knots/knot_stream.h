#pragma once
// The knots of a path one at a time, each made only when asked for: arc length, time, point and
// joint values. The one implementation of knot placement and timing: buildKnots collects it, the
// streaming planner consumes it knot by knot (memory independent of the knot count).

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "common/vec2.h"
#include "knots/knot_spec.h"

namespace trajlab {

class JointPath;
class Path;
class Scara;

struct Knot {
  int index = 0;              // k
  double arcLength = 0;       // s_k along the path [m]
  double time = 0;            // t_k [s], t_0 = 0
  Vec2 point = Vec2::Zero();  // P_k
  Joints q = Joints::Zero();  // the joint path at s_k: θ1 continuous along the path [rad]
};

// Where the knots are: arc length of knot k in closed form (no IK, nothing stored).
class KnotPlacement {
 public:
  // Throws Error naming the key, the value and the rule for bad knot settings, and for a
  // Deviation spec, which has no placement of its own until planning has resolved it into a
  // Segments spec (pipeline/knots_for_accuracy.h: resolveKnots). `path` must outlive it.
  KnotPlacement(const Path& path, const KnotSpec& spec);
  int segments() const { return n_; }  // n
  double arcLength(int k) const;       // s_k [m], k = 0 … n
  // T_k of segment k (P_{k−1} to P_k, k = 1 … n) under `timing` [s]. Throws Error "knots:
  // segment k … would last …" below limits::kMinSegmentDuration, and for taught timing unless
  // the knots are the vertices (Vertices mode) and `timing` has one time for each.
  double duration(int k, const TimingSpec& timing) const;

 private:
  void checkTaught(const TimingSpec& timing) const;
  const Path& path_;
  KnotSpec spec_;
  int n_ = 0;
  double d_ = 0, end_ = 0;  // interior and end segment lengths (Segments mode) [m]
};

class KnotStream {
 public:
  // Throws Error naming the key, the value and the rule for bad knot or timing settings. The
  // joint path must outlive the stream.
  KnotStream(const JointPath& jointPath, const KnotSpec& spec, const TimingSpec& timing);
  // The same on a joint path of its own (which checks the whole path against reach and limits).
  KnotStream(const Path& path, const KnotSpec& spec, const TimingSpec& timing, const Scara& robot);
  ~KnotStream();

  int segments() const { return placement_.segments(); }  // n
  bool done() const { return k_ > segments(); }
  // Knot k = 0, 1, …, n in turn. Throws Error "knot k: …" when the robot cannot reach it, and
  // "knots: segment k …" when the segment ending there lasts less than
  // limits::kMinSegmentDuration.
  Knot next();

 private:
  std::unique_ptr<JointPath> own_;  // the convenience constructor's joint path
  const JointPath& jointPath_;
  const Path& path_;
  KnotPlacement placement_;
  TimingSpec timing_;
  int k_ = 0;  // the next knot
  Knot previous_;
  std::size_t pathCursor_ = 0, jointCursor_ = 0;  // where the last knot's lookups ended
};

// Duration [s] of a segment of `length` [m] on a path of `pathLength` [m] (timing not checked;
// Taught timing times knots, not lengths: KnotPlacement::duration).
double segmentDuration(double length, double pathLength, const TimingSpec& timing);
// The checks of a knot spec that need no path: knots.segments within 1 … limits::kMaxSegments,
// knots.s within 1 … limits::kMaxEndFactor, knots.tolerance_cm positive and at most
// limits::kMaxToleranceCm. knotSpecProblems checks every mode's keys whatever the mode (a file
// holds them, a mode switch uses them) and returns every problem, e.g. "knots.tolerance_cm = 0
// must be positive [cm]" (empty: ok): the scenario file's check. checkKnotSpec throws the first
// problem of the keys the spec's mode uses (Segments: segments, s; Deviation: s, tolerance_cm).
std::vector<std::string> knotSpecProblems(const KnotSpec& spec);
void checkKnotSpec(const KnotSpec& spec);
// The same for timing ("timing.speed = -1 must be positive [m/s]" and likewise): every mode's
// value, or (checkTiming) the first problem of the mode's own.
std::vector<std::string> timingProblems(const TimingSpec& timing);
void checkTiming(const TimingSpec& timing);
// Throws Error "servo_period = 0 must be positive [s]" unless the servo period is positive,
// finite and at most limits::kMaxServoPeriod.
void checkServoPeriod(double servoPeriod);

}  // namespace trajlab
