#pragma once
// Knots in, servo-grid samples out: the on-line planner and the servo sampler chained, so that a
// knot pushed is planned as soon as the look-ahead allows and every grid time its pieces cover is
// handed on at once. The one such chain: the streaming planner (pipeline/stream_plan) and the
// emulated controller's trajectory CPU (emulator/trajectory_task) both run it, so a controller
// given the host's knots executes bit for bit what the host planned.

#include "eval/servo_sampler.h"
#include "plan/online_planner.h"

namespace trajlab {

class KnotSampler {
 public:
  // `segments` is the path's knot segment count n; `servoPeriod` [s] the sample grid's period.
  // Throws Error as OnlinePlanner and ServoSampler do.
  KnotSampler(const PlannerSettings& settings, int segments, double servoPeriod)
      : planner_(settings, segments), sampler_(0.0, servoPeriod) {}

  // Knot P_k (its time after the previous knot's); emit(t [s], piece) for each grid time now
  // planned, in time order.
  template <class Emit>
  void push(const JointKnot<double>& knot, Emit&& emit) {
    planner_.push(knot);
    tn_ = knot.t;
    drain(emit);
  }

  // The last knot was pushed: the rest of the grid, then t_n itself.
  template <class Emit>
  void finish(Emit&& emit) {
    planner_.finish();
    drain(emit);
    sampler_.finish(tn_, emit);
  }

  long pieces() const { return pieces_; }  // pieces planned so far

 private:
  template <class Emit>
  void drain(Emit& emit) {
    for (; planner_.hasPiece(); ++pieces_) sampler_.add(planner_.popPiece(), emit);
  }

  OnlinePlanner<double> planner_;
  ServoSampler sampler_;
  double tn_ = 0;    // the last knot's time [s]
  long pieces_ = 0;  // pieces planned
};

}  // namespace trajlab
