#pragma once
// Sampling pieces on the servo grid as they come: t_k = t_0 + k·dt while t_k < t_n − 1e-9·dt,
// then t_n itself. Each grid time is evaluated on the last piece starting at or before it
// (right-continuous at breaks). The one sampler: the stored pipeline feeds it a trajectory's
// pieces, the streaming planner feeds it pieces straight from the on-line planner.

#include <cmath>
#include <vector>

#include "plan/piece.h"

namespace trajlab {

class ServoSampler {
 public:
  // Throws Error "servo_period = 0 s must be positive" for dt ≤ 0.
  ServoSampler(double t0, double servoPeriod);

  // The next piece, in time order: grid times before its start are sampled on the previous one.
  // emit(t [s], piece) is called for every sample, in time order.
  template <class Emit>
  void add(const Piece<double>& piece, Emit&& emit) {
    if (started_) sampleBefore(piece.t0, emit);
    current_ = piece;
    started_ = true;
  }

  // After the last piece: the rest of the grid before tn [s], then tn itself.
  template <class Emit>
  void finish(double tn, Emit&& emit) {
    sampleBefore(tn - 1e-9 * dt_, emit);
    emit(tn, current_);
  }

 private:
  template <class Emit>
  void sampleBefore(double limit, Emit& emit) {
    for (double t = time(k_); t < limit; t = time(++k_)) emit(t, current_);
  }
  double time(long k) const { return t0_ + static_cast<double>(k) * dt_; }

  double t0_, dt_;
  long k_ = 0;  // the next grid index
  Piece<double> current_;
  bool started_ = false;
};

// At most how many samples the grid of a `duration` [s] motion has: floor(duration / dt) + 2 (a
// double, so that an absurd count stays a number to refuse). The one bound the stored and the
// streamed pipelines check.
inline double servoSampleBound(double duration, double servoPeriod) {
  return std::floor(duration / servoPeriod) + 2;
}

// The grid times alone, from t0 to tn [s] (the desired motion is sampled on them).
std::vector<double> servoTimes(double t0, double tn, double servoPeriod);

}  // namespace trajlab
