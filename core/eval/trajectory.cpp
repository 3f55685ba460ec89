#include "eval/trajectory.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"
#include "eval/evaluate_piece.h"

namespace trajlab {

JointState pieceState(const Piece<double>& piece, double tau) {
  const PieceValue<double> v = evaluatePiece(piece, tau);
  JointState s;
  for (int j = 0; j < kJoints; ++j) {
    s.q[j] = v.q[j];
    s.dq[j] = v.dq[j];
    s.ddq[j] = v.ddq[j];
    s.dddq[j] = v.dddq[j];
  }
  return s;
}

namespace {

double endOf(const Piece<double>& piece) {
  return piece.t0 + piece.duration;
}

}  // namespace

// --- Construction ---
Trajectory::Trajectory(std::vector<Piece<double>> pieces) : pieces_(std::move(pieces)) {
  if (pieces_.empty()) throw Error("a trajectory needs at least one piece");
  for (size_t i = 0; i < pieces_.size(); ++i) {
    const Piece<double>& p = pieces_[i];
    if (!(p.duration > 0))
      throw Error("piece " + std::to_string(i) + ": duration " + fmt(p.duration) +
                  " s is not positive");
    if (i > 0 && std::abs(p.t0 - endOf(pieces_[i - 1])) > 1e-9)
      throw Error("piece " + std::to_string(i) + " starts at " + fmt(p.t0) +
                  " s, not where the previous one ends (" + fmt(endOf(pieces_[i - 1])) + " s)");
  }
}

void Trajectory::requireNonEmpty() const {
  if (pieces_.empty()) throw Error("the trajectory is empty");
}

double Trajectory::startTime() const {
  requireNonEmpty();
  return pieces_.front().t0;
}

double Trajectory::endTime() const {
  requireNonEmpty();
  return endOf(pieces_.back());
}

// --- Evaluation ---
void Trajectory::requireInside(double t) const {
  if (!(t >= startTime() - kTimeTolerance && t <= endTime() + kTimeTolerance))
    throw Error("time " + fmt(t) + " s is outside the trajectory [" + fmt(startTime()) + ", " +
                fmt(endTime()) + "] s");
}

int Trajectory::pieceAt(double t) const {
  requireInside(t);
  // The last piece starting at or before t (the first one for t just before the start).
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                             [](double time, const Piece<double>& p) { return time < p.t0; });
  return std::max(0, static_cast<int>(it - pieces_.begin()) - 1);
}

JointState Trajectory::at(double t) const {
  const int i = pieceAt(t);
  return pieceState(pieces_[i], t - pieces_[i].t0);
}

JointState Trajectory::leftLimit(double t) const {
  if (!(t > startTime() && t <= endTime() + kTimeTolerance))
    throw Error("left limit at " + fmt(t) + " s is outside (" + fmt(startTime()) + ", " +
                fmt(endTime()) + "] s");
  // The last piece starting strictly before t.
  auto it = std::lower_bound(pieces_.begin(), pieces_.end(), t,
                             [](const Piece<double>& p, double time) { return p.t0 < time; });
  const Piece<double>& p = *(it - 1);
  return pieceState(p, t - p.t0);
}

// --- Times ---
// Boundaries as at() sees them: an interior break is where the next piece starts.
std::vector<double> Trajectory::knotTimes() const {
  std::vector<double> times = {startTime()};
  for (size_t i = 0; i < pieces_.size(); ++i)
    if (pieces_[i].endsAtKnot)
      times.push_back(i + 1 < pieces_.size() ? pieces_[i + 1].t0 : endTime());
  return times;
}

std::vector<double> Trajectory::breakTimes() const {
  std::vector<double> times;
  times.reserve(pieces_.size() + 1);
  for (const Piece<double>& p : pieces_) times.push_back(p.t0);
  times.push_back(endTime());
  return times;
}

}  // namespace trajlab
