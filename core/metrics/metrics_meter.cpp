#include "metrics/metrics_meter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "joint_path/joint_path.h"
#include "metrics/piece_derivative.h"
#include "metrics/poly_extremes.h"

namespace trajlab {

namespace {

void accumulate(ErrorStats& stats, double value) {
  stats.max = std::max(stats.max, value);
  stats.mean += value;
}

}  // namespace

// --- Samples ---
void SampleMeter::add(const Sample& s, const Joints& desiredQ) {
  accumulate(sums_.cartesianError, (s.tool - s.desired).norm());
  near_ = jointPath_.path().nearest(s.tool, near_);
  accumulate(sums_.geometricCartesianError, near_.distance);
  const Joints nearQ = jointPath_.at(near_.s, near_.point, cursor_);
  for (int j = 0; j < kJoints; ++j) {
    JointMetrics& jm = sums_.joints[j];
    accumulate(jm.pathError, std::abs(s.q[j] - desiredQ[j]));
    accumulate(jm.geometricPathError, std::abs(s.q[j] - nearQ[j]));
    jm.meanVel += std::abs(s.dq[j]);
    jm.meanAcc += std::abs(s.ddq[j]);
  }
  ++count_;
}

void SampleMeter::finishInto(Metrics& m) const {
  if (count_ == 0) throw std::logic_error("SampleMeter: no samples");
  const double count = static_cast<double>(count_);
  const auto mean = [count](const ErrorStats& sum) {
    return ErrorStats{sum.max, sum.mean / count};
  };
  m.cartesianError = mean(sums_.cartesianError);
  m.geometricCartesianError = mean(sums_.geometricCartesianError);
  for (int j = 0; j < kJoints; ++j) {
    const JointMetrics& sum = sums_.joints[j];
    JointMetrics& jm = m.joints[j];
    jm.pathError = mean(sum.pathError);
    jm.geometricPathError = mean(sum.geometricPathError);
    jm.meanVel = sum.meanVel / count;
    jm.meanAcc = sum.meanAcc / count;
  }
}

// --- Pieces and knots ---
void MetricsMeter::addKnotTime(double t) {
  if (current_ && t < current_->t0)
    throw std::logic_error("MetricsMeter: a knot time came after a piece that starts later");
  pendingKnots_.push_back(t);
  ++knotsAdded_;
}

void MetricsMeter::addPiece(const Piece<double>& piece) {
  // Exact maxima of the finite parts (closed intervals: left limits included).
  for (int j = 0; j < kJoints; ++j) {
    JointMetrics& jm = m_.joints[j];
    jm.maxVel = std::max(jm.maxVel, pieceMaxAbs(piece, j, 1));
    jm.maxAcc = std::max(jm.maxAcc, pieceMaxAbs(piece, j, 2));
    jm.maxJerk = std::max(jm.maxJerk, pieceMaxAbs(piece, j, 3));
    const PieceDerivative q = pieceDerivative(piece, j, 0);
    const auto [least, largest] = rangeOnInterval(q.c.data(), q.degree, piece.duration);
    const JointLimit& limit = jointLimits_[j];
    jm.limitExcess = std::max({jm.limitExcess, limit.lo - least, largest - limit.hi});
  }
  limits_.addPiece(piece);

  // The knots before this piece's start now have both neighbours known.
  while (current_ && !pendingKnots_.empty() && pendingKnots_.front() < piece.t0) {
    classify(pendingKnots_.front(), knotsAdded_ - static_cast<long>(pendingKnots_.size()) == 0,
             false);
    pendingKnots_.pop_front();
  }

  // The break where it starts: from rest at t_0, else from the previous piece's end state there.
  const JointState after = pieceState(piece, 0);
  if (!current_) {
    startTime_ = piece.t0;
    addBreak(piece.t0, JointState{}, after);
  } else {
    addBreak(piece.t0, pieceState(*current_, piece.t0 - current_->t0), after);
  }
  previous_ = std::move(current_);
  current_ = piece;
}

void MetricsMeter::addBreak(double t, const JointState& before, const JointState& after) {
  limits_.addBreak(t, before, after);
  for (int j = 0; j < kJoints; ++j) {
    const double dv = after.dq[j] - before.dq[j];
    if (std::abs(dv) <= kVelocityJumpTolerance) continue;
    JointMetrics& jm = m_.joints[j];
    ++jm.impulseCount;
    jumpSum_[j] += std::abs(dv);
    if (listKnots_) jm.impulses.push_back({t, dv});
  }
}

void MetricsMeter::classify(double t, bool first, bool last) {
  // Trajectory::at(t): the last piece starting at or before t (current_); leftLimit(t): the last
  // piece starting strictly before it. The robot is at rest outside [t_0, t_n].
  const Piece<double>& left = current_->t0 < t || !previous_ ? *current_ : *previous_;
  const JointState before = first ? JointState{} : pieceState(left, t - left.t0);
  const JointState after = last ? JointState{} : pieceState(*current_, t - current_->t0);
  Continuity c = Continuity::C2;
  for (int j = 0; j < kJoints; ++j) {
    if (std::abs(after.dq[j] - before.dq[j]) > kVelocityJumpTolerance)
      c = Continuity::C0;
    else if (std::abs(after.ddq[j] - before.ddq[j]) > kAccelerationJumpTolerance)
      c = std::min(c, Continuity::C1);
  }
  ++m_.continuityCount[static_cast<int>(c)];
  if (listKnots_) m_.continuity.push_back(c);
}

Metrics MetricsMeter::finish() {
  if (!current_) throw std::logic_error("MetricsMeter: no pieces");
  // The end: a jump to rest after the last piece, then the knots not yet classified.
  const double end = current_->t0 + current_->duration;
  addBreak(end, pieceState(*current_, end - current_->t0), JointState{});
  while (!pendingKnots_.empty()) {
    const long k = knotsAdded_ - static_cast<long>(pendingKnots_.size());
    classify(pendingKnots_.front(), k == 0, pendingKnots_.size() == 1);
    pendingKnots_.pop_front();
  }

  Metrics m = std::move(m_);
  m.listed = listKnots_;
  m.limitChecks = limits_.checks();
  m.duration = end - startTime_;
  samples_.finishInto(m);
  for (int j = 0; j < kJoints; ++j)
    m.joints[j].meanAccInclImpulses = m.joints[j].meanAcc + jumpSum_[j] / m.duration;
  return m;
}

}  // namespace trajlab
