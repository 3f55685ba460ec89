#pragma once
// Table 2 measured while a motion is sampled: knots, pieces and servo samples go in as they are
// made, each in time order, and the metrics come out at the end. Memory does not grow with the
// motion (but for the per-knot lists, when kept). The one implementation of the measures: the
// stored pipeline (planMethod) and the on-line one (measureMethods) both feed a meter, so their
// values agree bit for bit.

#include <array>
#include <cstddef>
#include <deque>
#include <optional>

#include "eval/sample.h"
#include "eval/trajectory.h"
#include "joint_path/joint_path.h"
#include "metrics/limit_meter.h"
#include "metrics/metrics.h"
#include "path/path.h"

namespace trajlab {

// Tolerances below which a jump counts as continuous: velocity [rad/s], acceleration [rad/s²].
constexpr double kVelocityJumpTolerance = 1e-9;
constexpr double kAccelerationJumpTolerance = 1e-7;

// The sample-based measures of a motion: both path errors and the means of |q̇|, |q̈|. The nearest
// path point is searched from the previous sample's.
class SampleMeter {
 public:
  // `jointPath` (and its path) must outlive the meter.
  explicit SampleMeter(const JointPath& jointPath) : jointPath_(jointPath) {}

  // The next servo sample (s.desired set: p_d at s.t) and the desired joint values there [rad].
  void add(const Sample& s, const Joints& desiredQ);
  long count() const { return count_; }
  // The errors and means into `m` (path errors, geometric errors, meanVel, meanAcc); at least one
  // sample must have been added.
  void finishInto(Metrics& m) const;

 private:
  const JointPath& jointPath_;
  Metrics sums_;            // the sums of the means, the maxima
  Path::Nearest near_;      // the last sample's nearest path point
  std::size_t cursor_ = 0;  // where the joint path's last lookup ended
  long count_ = 0;
};

// Everything Table 2 reports of a planned motion: the samples' measures, the exact maxima of
// |q̇|, |q̈|, |d³q/dt³| from the pieces, the velocity jumps at every break (the robot at rest
// before t_0 and after t_n), the continuity class at every knot and the rate-limit checks
// (LimitMeter).
class MetricsMeter {
 public:
  // `listKnots`: keep the per-knot lists (Metrics::continuity, JointMetrics::impulses) besides
  // the counts. `limits` (SI): the robot's rate limits to check (RobotSpec::rateLimits()).
  // `jointPath` must outlive the meter.
  MetricsMeter(const JointPath& jointPath, bool listKnots, const RateLimits& limits = {})
      : samples_(jointPath),
        listKnots_(listKnots),
        jointLimits_(jointPath.robot().params().limits),
        limits_(limits) {}

  // Knot k = 0, 1, …, n: its time t_k [s], before every piece that starts after it.
  void addKnotTime(double t);
  // The next piece of the trajectory, in time order (pieces follow each other without gaps).
  void addPiece(const Piece<double>& piece);
  // The next servo sample and the desired joint values at its time (SampleMeter::add).
  void addSample(const Sample& s, const Joints& desiredQ) { samples_.add(s, desiredQ); }

  // After the last knot, piece and sample: the metrics. Throws std::logic_error when no piece or
  // sample came.
  Metrics finish();

 private:
  // Knot time t's continuity from the pieces around it (Trajectory::at and leftLimit there).
  void classify(double t, bool first, bool last);
  void addBreak(double t, const JointState& before, const JointState& after);

  SampleMeter samples_;
  bool listKnots_;
  std::array<JointLimit, kJoints> jointLimits_;  // the robot's [lo, hi] per joint [rad]
  LimitMeter limits_;
  Metrics m_;
  std::deque<double> pendingKnots_;  // knot times not yet classified
  long knotsAdded_ = 0;
  std::optional<Piece<double>> previous_, current_;  // the last two pieces
  double startTime_ = 0;
  std::array<double, kJoints> jumpSum_{};  // Σ|Δv| per joint [rad/s]
};

}  // namespace trajlab
