#pragma once
// Knots in, servo-grid samples out: the on-line planner and the servo sampler chained, so that a
// knot pushed is planned as soon as the look-ahead allows and every grid time its pieces cover is
// handed on at once. The one such chain: the streaming planner (pipeline/stream_plan) and the
// emulated controller's trajectory CPU (emulator/trajectory_task) both run it, so a controller
// given the host's knots executes bit for bit what the host planned.

#include "eval/servo_sampler.h"
#include "plan/online_planner.h"
#include "plan/planner_settings.h"

namespace trajlab {

class KnotSampler {
 public:
  // The onPiece of a caller that wants the samples alone.
  struct IgnorePiece {
    void operator()(const Piece<double>&) const {}
  };

  // `segments` is the path's knot segment count n; `servoPeriod` [s] the sample grid's period.
  // Throws Error as OnlinePlanner and ServoSampler do.
  KnotSampler(const PlannerSettings& settings, int segments, double servoPeriod)
      : planner_(settings, segments), sampler_(0.0, servoPeriod) {}

  // Knot P_k (its time after the previous knot's); emit(t [s], piece) for each grid time now
  // planned, in time order, and onPiece(piece) for each piece planned, in time order, before its
  // samples.
  template <class Emit, class OnPiece = IgnorePiece>
  void push(const JointKnot<double>& knot, Emit&& emit, OnPiece&& onPiece = {}) {
    planner_.push(knot);
    tn_ = knot.t;
    drain(emit, onPiece);
  }

  // The last knot was pushed: the rest of the grid, then t_n itself.
  template <class Emit, class OnPiece = IgnorePiece>
  void finish(Emit&& emit, OnPiece&& onPiece = {}) {
    planner_.finish();
    drain(emit, onPiece);
    sampler_.finish(tn_, emit);
  }

  long pieces() const { return pieces_; }  // pieces planned so far
  // The planner's segments per block; 0 when it plans the whole path at once (OnlinePlanner).
  int blockSize() const { return planner_.blockSize(); }

 private:
  template <class Emit, class OnPiece>
  void drain(Emit& emit, OnPiece& onPiece) {
    for (; planner_.hasPiece(); ++pieces_) {
      const Piece<double> piece = planner_.popPiece();
      onPiece(piece);
      sampler_.add(piece, emit);
    }
  }

  OnlinePlanner<double> planner_;
  ServoSampler sampler_;
  double tn_ = 0;    // the last knot's time [s]
  long pieces_ = 0;  // pieces planned
};

}  // namespace trajlab
