#include "pipeline/stream_plan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/error.h"
#include "eval/evaluate_piece.h"
#include "io/number_text.h"
#include "plan/online_planner.h"

namespace trajlab {

// --- Knots one at a time ---
KnotStream::KnotStream(const Path& path, const KnotSpec& spec, const TimingSpec& timing)
    : path_(path), spec_(spec), timing_(timing) {
  // The settings are checked by the functions buildKnots uses (same messages), on a tiny case.
  if (spec.mode == KnotSpec::Mode::Vertices) {
    n_ = static_cast<int>(knotArcLengths(path, spec).size()) - 1;
  } else {
    KnotSpec check = spec;
    check.segments = std::min(spec.segments, 1);
    knotArcLengths(path, check);
    n_ = spec.segments;
    if (n_ > 1) {
      d_ = path.length() / (n_ - 2 + 2 / spec.s);
      end_ = d_ / spec.s;
    }
  }
  segmentDurations({path.length()}, timing);
  // Two passes without IK: the total length (duration timing needs it), then t_n.
  for (int k = 1; k <= n_; ++k) totalLength_ += arcLength(k) - arcLength(k - 1);
  for (int k = 0; k <= n_; ++k) endTime_ = next().time;
  restart();
}

double KnotStream::arcLength(int k) const {
  if (spec_.mode == KnotSpec::Mode::Vertices) return path_.vertexArcLengths()[k];
  if (k == 0) return 0;
  if (k == n_) return path_.length();
  return end_ + (k - 1) * d_;
}

double KnotStream::duration(double length) const {
  // As segmentDurations.
  switch (timing_.mode) {
    case TimingSpec::Mode::Speed: return length / timing_.speed;
    case TimingSpec::Mode::Duration: return timing_.duration * (length / totalLength_);
    case TimingSpec::Mode::Equal: return timing_.segmentTime;
  }
  return 0;
}

KnotStream::Place KnotStream::next() {
  const double s = arcLength(k_);
  if (k_ > 0) time_ = time_ + duration(s - previousArc_);
  previousArc_ = s;
  ++k_;
  return {s, time_};
}

void KnotStream::restart() {
  k_ = 0;
  previousArc_ = 0;
  time_ = 0;
}

// --- Plan and sample on-line ---
StreamSummary streamPlan(const Scenario& scenario, std::optional<Method> method,
                         const std::function<void(const Sample&)>& onSample) {
  checkServoPeriod(scenario.servoPeriod);
  const Scara robot(scenario.robot.params());
  const Path path = scenario.path.build();
  checkPathReachable(path, robot);
  KnotStream knots(path, scenario.knots, scenario.timing);
  PlannerSettings settings = scenario.planner;
  if (method) settings.method = *method;
  const int n = knots.segments();
  validate(settings, n);
  OnlinePlanner<double> planner(settings, n);

  // The servo grid of servoTimes(t_0, t_n, dt): t_0 + k·dt while before t_n (within 1e-9·dt),
  // then t_n. A sample belongs to the last piece starting at or before it (as statesAt).
  StreamSummary summary{n, 0, 0};
  const double dt = scenario.servoPeriod, tn = knots.endTime();
  long k = 0;
  Piece<double> current;
  bool started = false;
  Sample sample;
  const auto emitAt = [&](double t) {
    const PieceValue<double> v = evaluatePiece<double, 2>(current, t - current.t0);
    sample.t = t;
    sample.q = {v.q[0], v.q[1]};
    sample.dq = {v.dq[0], v.dq[1]};
    sample.ddq = {v.ddq[0], v.ddq[1]};
    sample.tool = robot.forward(sample.q);
    onSample(sample);
    ++summary.samples;
  };
  // Samples of the current piece before `limit` [s].
  const auto sampleBefore = [&](double limit) {
    for (;; ++k) {
      const double t = static_cast<double>(k) * dt;
      if (t >= tn - 1e-9 * dt || !(t < limit)) return;
      emitAt(t);
    }
  };
  const auto drain = [&] {
    while (planner.hasPiece()) {
      Piece<double> piece = planner.popPiece();
      if (started) sampleBefore(piece.t0);
      current = piece;
      started = true;
      ++summary.pieces;
    }
  };

  // Knots: place, IK with θ1 unwrapped from knot to knot (buildKnots' errors), push.
  double near = 0;
  for (int i = 0; i <= n; ++i) {
    const KnotStream::Place place = knots.next();
    Joints q;
    try {
      q = robot.inverse(path.pointAt(place.arcLength), near);
    } catch (const Error& e) {
      throw Error("knot " + std::to_string(i) + ": " + e.what());
    }
    near = q[0];
    planner.push({place.time, {q[0], q[1]}});
    drain();
  }
  planner.finish();
  drain();
  sampleBefore(std::numeric_limits<double>::infinity());
  emitAt(tn);
  return summary;
}

StreamSummary streamTrajectoryCsv(const Scenario& scenario, std::optional<Method> method,
                                  std::ostream& out) {
  out << "t,q1,q2,dq1,dq2,ddq1,ddq2,x,y\n";
  std::string row;
  return streamPlan(scenario, method, [&](const Sample& s) {
    const double values[] = {s.t,      s.q[0],   s.q[1],     s.dq[0],   s.dq[1],
                             s.ddq[0], s.ddq[1], s.tool.x(), s.tool.y()};
    row.clear();
    for (size_t c = 0; c < std::size(values); ++c) {
      if (c) row += ',';
      row += exactNumber(values[c]);
    }
    row += '\n';
    out.write(row.data(), static_cast<std::streamsize>(row.size()));
  });
}

}  // namespace trajlab
