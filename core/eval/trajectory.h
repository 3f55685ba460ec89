#pragma once
// A planned joint trajectory as a value: the planner's pieces, evaluated exactly at any time.

#include <vector>

#include "common/vec2.h"
#include "plan/piece.h"

namespace trajlab {

// The state of both joints at one time.
struct JointState {
  Joints q = Joints::Zero();     // [rad]
  Joints dq = Joints::Zero();    // [rad/s]
  Joints ddq = Joints::Zero();   // [rad/s²] (finite part)
  Joints dddq = Joints::Zero();  // [rad/s³]
};

// Times this close outside [startTime, endTime] count as the ends [s]: a piece's t0 + duration
// can miss the next knot time by rounding.
constexpr double kTimeTolerance = 1e-9;

// A piece's state at local time tau [s] (position and three derivatives): what Trajectory::at
// and leftLimit return, for callers that hold the pieces themselves (the metrics meter).
JointState pieceState(const Piece<double>& piece, double tau);

class Trajectory {
 public:
  Trajectory() = default;  // empty; every query but empty() and pieces() throws
  // Throws Error when pieces is empty, a duration is not positive, or a piece does not start where
  // the previous one ends (to 1e-9 s).
  explicit Trajectory(std::vector<Piece<double>> pieces);

  bool empty() const { return pieces_.empty(); }
  const std::vector<Piece<double>>& pieces() const { return pieces_; }
  double startTime() const;  // t_0 [s]
  double endTime() const;    // t_n [s]
  double duration() const { return endTime() - startTime(); }

  // State at t [s], right-continuous at breaks; at endTime the end state (left limit there).
  // Throws Error for t outside [startTime, endTime] by more than kTimeTolerance (no clamping:
  // outside, the robot's state is the caller's business, e.g. at rest).
  JointState at(double t) const;
  // Limit from the left at t ∈ (startTime, endTime] (end tolerance as at()); equals at(t)
  // wherever the pieces are smooth.
  JointState leftLimit(double t) const;

  // Knot times t_0 … t_n [s] (piece ends that are knots, LSPB blend breaks excluded). Interior
  // ones are the next piece's start, where at() changes piece.
  std::vector<double> knotTimes() const;
  // All piece boundaries, t_0 … t_n with every interior break (the next piece's start) [s].
  std::vector<double> breakTimes() const;

 private:
  int pieceAt(double t) const;  // index of the piece holding t, right-continuous
  void requireInside(double t) const;
  void requireNonEmpty() const;
  std::vector<Piece<double>> pieces_;
};

}  // namespace trajlab
