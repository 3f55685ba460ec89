#include "knots/knot_stream.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/limits.h"
#include "joint_path/joint_path.h"
#include "path/path.h"
#include "robot/scara.h"

namespace trajlab {

namespace {

// The problem of a value that must be positive and at most `most`, or "" when it is.
std::string positiveProblem(double value, const char* key, const char* unit, double most) {
  if (!(value > 0) || !std::isfinite(value))
    return std::string(key) + " = " + fmt(value) + " must be positive [" + unit + "]";
  if (!(value <= most))
    return std::string(key) + " = " + fmtBeside(value, most) + " must be at most " +
           fmtBeside(most, value) + " [" + unit + "]";
  return "";
}

// The problems among `found` (empty texts are none); throws the first.
std::vector<std::string> listed(std::initializer_list<std::string> found) {
  std::vector<std::string> problems;
  for (const std::string& p : found)
    if (!p.empty()) problems.push_back(p);
  return problems;
}
void throwFirst(const std::vector<std::string>& problems) {
  if (!problems.empty()) throw Error(problems.front());
}

// Each timing value's problem, or "".
std::string speedProblem(const TimingSpec& t) {
  return positiveProblem(t.speed, "timing.speed", "m/s", limits::kMaxSpeed);
}
std::string durationProblem(const TimingSpec& t) {
  return positiveProblem(t.duration, "timing.duration", "s", limits::kMaxDuration);
}
std::string segmentTimeProblem(const TimingSpec& t) {
  return positiveProblem(t.segmentTime, "timing.segment_time", "s", limits::kMaxSegmentTime);
}

// The first problem of the taught times, or "": each finite, the first from 0 to
// limits::kMaxDuration, each greater than the one before; none at all only outside Taught mode.
std::string timesProblem(const TimingSpec& t) {
  if (t.times.empty())
    return t.mode == TimingSpec::Mode::Taught
               ? "timing.times is empty: timing.mode = \"taught\" needs one time per path vertex "
                 "[s]"
               : "";
  const auto at = [](std::size_t i) { return "timing.times[" + std::to_string(i) + "]"; };
  if (t.times.size() > static_cast<std::size_t>(limits::kMaxPathPoints))
    return "timing.times has " + std::to_string(t.times.size()) + " times, more than the " +
           std::to_string(limits::kMaxPathPoints) + " path vertices TrajLab takes";
  for (std::size_t i = 0; i < t.times.size(); ++i) {
    const double v = t.times[i];
    if (!std::isfinite(v)) return at(i) + " = " + fmt(v) + " must be a finite time [s]";
    if (i == 0 && !(v >= 0 && v <= limits::kMaxDuration))
      return at(0) + " = " + fmtBeside(v, v < 0 ? 0 : limits::kMaxDuration) +
             " must be from 0 to " + fmt(limits::kMaxDuration) + " [s]";
    if (i > 0 && !(v > t.times[i - 1]))
      return at(i) + " = " + fmtBeside(v, t.times[i - 1]) + " must be greater than " + at(i - 1) +
             " = " + fmtBeside(t.times[i - 1], v) + ": taught times increase [s]";
    if (!(v - t.times[0] <= limits::kMaxDuration))
      return at(i) + " = " + fmt(v) + " is more than " + fmt(limits::kMaxDuration) + " s after " +
             at(0) + " = " + fmt(t.times[0]) + " [s]";
  }
  return "";
}

}  // namespace

std::vector<std::string> timingProblems(const TimingSpec& timing) {
  // Every mode's value: a file or a --set may hold them all, and a mode switch uses them.
  return listed({speedProblem(timing), durationProblem(timing), segmentTimeProblem(timing),
                 timesProblem(timing)});
}

void checkTiming(const TimingSpec& timing) {
  switch (timing.mode) {
    case TimingSpec::Mode::Speed:
      return throwFirst(listed({speedProblem(timing)}));
    case TimingSpec::Mode::Duration:
      return throwFirst(listed({durationProblem(timing)}));
    case TimingSpec::Mode::Equal:
      return throwFirst(listed({segmentTimeProblem(timing)}));
    case TimingSpec::Mode::Taught:
      return throwFirst(listed({timesProblem(timing)}));
  }
}

void checkServoPeriod(double servoPeriod) {
  throwFirst(listed({positiveProblem(servoPeriod, "servo_period", "s", limits::kMaxServoPeriod)}));
}

double segmentDuration(double length, double pathLength, const TimingSpec& timing) {
  switch (timing.mode) {
    case TimingSpec::Mode::Speed:
      return length / timing.speed;
    case TimingSpec::Mode::Duration:
      return timing.duration * (length / pathLength);
    case TimingSpec::Mode::Equal:
    case TimingSpec::Mode::Taught:  // timed by knot, not by length (KnotPlacement::duration)
      break;
  }
  return timing.segmentTime;
}

namespace {

// Each knot value's problem, or "".
std::string segmentsProblem(const KnotSpec& spec) {
  if (spec.segments >= 1 && spec.segments <= limits::kMaxSegments) return "";
  return "knots.segments = " + std::to_string(spec.segments) + " " +
         integerRangeRule(1, limits::kMaxSegments);
}
std::string endFactorProblem(const KnotSpec& spec) {
  if (!(spec.s >= 1) || !std::isfinite(spec.s))
    return "knots.s = " + fmtBeside(spec.s, 1) + " must be at least 1";
  if (!(spec.s <= limits::kMaxEndFactor))
    return "knots.s = " + fmtBeside(spec.s, limits::kMaxEndFactor) + " must be at most " +
           fmtBeside(limits::kMaxEndFactor, spec.s);
  return "";
}
std::string toleranceProblem(const KnotSpec& spec) {
  return positiveProblem(spec.toleranceCm, "knots.tolerance_cm", "cm", limits::kMaxToleranceCm);
}

}  // namespace

std::vector<std::string> knotSpecProblems(const KnotSpec& spec) {
  // Every mode's value, as timingProblems.
  return listed({segmentsProblem(spec), endFactorProblem(spec), toleranceProblem(spec)});
}

void checkKnotSpec(const KnotSpec& spec) {
  switch (spec.mode) {
    case KnotSpec::Mode::Vertices:
      return;
    case KnotSpec::Mode::Segments:
      return throwFirst(listed({segmentsProblem(spec), endFactorProblem(spec)}));
    case KnotSpec::Mode::Deviation:
      return throwFirst(listed({endFactorProblem(spec), toleranceProblem(spec)}));
  }
}

KnotPlacement::KnotPlacement(const Path& path, const KnotSpec& spec) : path_(path), spec_(spec) {
  if (spec.mode == KnotSpec::Mode::Vertices) {
    // Taught points: the polyline's own vertices, or a compound path's piece ends.
    if (path.kind() != Path::Kind::Polyline && path.kind() != Path::Kind::Compound)
      throw Error("knots.mode = \"vertices\" needs a polyline or compound path, the path is " +
                  std::string(path.kind() == Path::Kind::Arc ? "an arc" : "freehand"));
    n_ = static_cast<int>(path.vertices().size()) - 1;
    return;
  }
  checkKnotSpec(spec);
  // A tolerance is no placement: planning turns it into n first.
  if (spec.mode == KnotSpec::Mode::Deviation)
    throw Error("knots.mode = \"deviation\" (knots.tolerance_cm = " + fmt(spec.toleranceCm) +
                ") is placed only once planning has found its n (resolveKnots)");
  // n segments: d/s, d, …, d, d/s with d = L / (n − 2 + 2/s); n = 1 is the whole path.
  n_ = spec.segments;
  if (n_ > 1) {
    d_ = path.length() / (n_ - 2 + 2 / spec.s);
    end_ = d_ / spec.s;
  }
}

double KnotPlacement::arcLength(int k) const {
  if (spec_.mode == KnotSpec::Mode::Vertices) return path_.vertexArcLengths()[k];
  if (k == 0) return 0;
  if (k == n_) return path_.length();
  return end_ + (k - 1) * d_;
}

void KnotPlacement::checkTaught(const TimingSpec& timing) const {
  if (timing.mode != TimingSpec::Mode::Taught) return;
  if (spec_.mode != KnotSpec::Mode::Vertices)
    throw Error(std::string("timing.mode = \"taught\" times the path's vertices: it needs ") +
                "knots.mode = \"vertices\", not \"" +
                (spec_.mode == KnotSpec::Mode::Segments ? "segments" : "deviation") + "\"");
  if (timing.times.size() != static_cast<std::size_t>(n_) + 1)
    throw Error("timing.times has " + std::to_string(timing.times.size()) + " times and the path " +
                std::to_string(n_ + 1) +
                " vertices: a taught trajectory gives each vertex one time");
}

double KnotPlacement::duration(int k, const TimingSpec& timing) const {
  checkTaught(timing);
  const double T = timing.mode == TimingSpec::Mode::Taught
                       ? timing.times[k] - timing.times[k - 1]
                       : segmentDuration(arcLength(k) - arcLength(k - 1), path_.length(), timing);
  if (!(T >= limits::kMinSegmentDuration))
    throw Error("knots: segment " + std::to_string(k) + " (P" + std::to_string(k - 1) + " to P" +
                std::to_string(k) + ") would last " + fmtBeside(T, limits::kMinSegmentDuration) +
                " s, less than the " + fmtBeside(limits::kMinSegmentDuration, T) +
                " s TrajLab plans (fewer segments, a smaller knots.s or a lower speed)");
  return T;
}

KnotStream::KnotStream(const JointPath& jointPath, const KnotSpec& spec, const TimingSpec& timing)
    : jointPath_(jointPath),
      path_(jointPath.path()),
      placement_(jointPath.path(), spec),
      timing_(timing) {
  checkTiming(timing);
}

KnotStream::KnotStream(const Path& path, const KnotSpec& spec, const TimingSpec& timing,
                       const Scara& robot)
    : own_(std::make_unique<JointPath>(path, robot)),
      jointPath_(*own_),
      path_(own_->path()),
      placement_(own_->path(), spec),
      timing_(timing) {
  checkTiming(timing);
}

KnotStream::~KnotStream() = default;

Knot KnotStream::next() {
  if (done())
    throw Error("knot " + std::to_string(k_) + " asked of a path of " + std::to_string(segments()) +
                " segments");
  // Place and time: t_k = t_{k−1} + T_{k−1}, from t_0 = 0.
  Knot knot;
  knot.index = k_;
  knot.arcLength = placement_.arcLength(k_);
  if (k_ > 0) knot.time = previous_.time + placement_.duration(k_, timing_);
  // Both lookups walk on from the previous knot's (JointPath::at(s) there, bit for bit).
  const double s = std::clamp(knot.arcLength, 0.0, path_.length());
  knot.point = path_.pointAt(s, pathCursor_);

  // Joint values: the joint path's, θ1 continuous along the path.
  try {
    knot.q = jointPath_.at(s, knot.point, jointCursor_);
  } catch (const Error& e) {
    throw Error("knot " + std::to_string(k_) + ": " + e.what());
  }
  previous_ = knot;
  ++k_;
  return knot;
}

}  // namespace trajlab
