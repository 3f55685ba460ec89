#include "knots/knot_set.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"
#include "path/path.h"
#include "robot/scara.h"

namespace trajlab {

double KnotSet::desiredArcLength(double t) const {
  if (t <= time.front()) return arcLength.front();
  if (t >= time.back()) return arcLength.back();
  const auto it = std::upper_bound(time.begin(), time.end(), t);
  const size_t i = static_cast<size_t>(it - time.begin()) - 1;
  const double u = (t - time[i]) / (time[i + 1] - time[i]);
  return arcLength[i] + u * (arcLength[i + 1] - arcLength[i]);
}

std::vector<double> knotArcLengths(const Path& path, const KnotSpec& spec) {
  const double length = path.length();
  if (spec.mode == KnotSpec::Mode::Vertices) {
    // Taught points: the polyline's own vertices.
    if (path.kind() != Path::Kind::Polyline)
      throw Error("knots.mode = \"vertices\" needs a polyline path, the path is " +
                  std::string(path.kind() == Path::Kind::Arc ? "an arc" : "freehand"));
    return path.vertexArcLengths();
  }

  // n segments: d/s, d, …, d, d/s with d = L / (n − 2 + 2/s); n = 1 is the whole path.
  const int n = spec.segments;
  if (n < 1) throw Error("knots.segments = " + std::to_string(n) + " must be at least 1");
  if (!(spec.s >= 1) || !std::isfinite(spec.s))
    throw Error("knots.s = " + fmt(spec.s) + " must be at least 1");
  std::vector<double> s(n + 1);
  s[0] = 0;
  if (n == 1) {
    s[1] = length;
    return s;
  }
  const double d = length / (n - 2 + 2 / spec.s);
  const double end = d / spec.s;
  for (int k = 1; k < n; ++k) s[k] = end + (k - 1) * d;
  s[n] = length;
  return s;
}

std::vector<double> segmentDurations(const std::vector<double>& lengths, const TimingSpec& timing) {
  double total = 0;
  for (double l : lengths) total += l;
  std::vector<double> durations;
  durations.reserve(lengths.size());
  switch (timing.mode) {
    case TimingSpec::Mode::Speed:
      if (!(timing.speed > 0) || !std::isfinite(timing.speed))
        throw Error("timing.speed = " + fmt(timing.speed) + " must be positive [m/s]");
      for (double l : lengths) durations.push_back(l / timing.speed);
      break;
    case TimingSpec::Mode::Duration:
      if (!(timing.duration > 0) || !std::isfinite(timing.duration))
        throw Error("timing.duration = " + fmt(timing.duration) + " must be positive [s]");
      for (double l : lengths) durations.push_back(timing.duration * (l / total));
      break;
    case TimingSpec::Mode::Equal:
      if (!(timing.segmentTime > 0) || !std::isfinite(timing.segmentTime))
        throw Error("timing.segment_time = " + fmt(timing.segmentTime) + " must be positive [s]");
      durations.assign(lengths.size(), timing.segmentTime);
      break;
  }
  return durations;
}

KnotSet buildKnots(const Path& path, const KnotSpec& spec, const TimingSpec& timing,
                   const Scara& robot) {
  KnotSet knots;
  knots.arcLength = knotArcLengths(path, spec);

  // Times: accumulate the segment durations from t_0 = 0.
  std::vector<double> lengths;
  for (size_t k = 1; k < knots.arcLength.size(); ++k)
    lengths.push_back(knots.arcLength[k] - knots.arcLength[k - 1]);
  const std::vector<double> durations = segmentDurations(lengths, timing);
  knots.time.assign(1, 0.0);
  for (double d : durations) knots.time.push_back(knots.time.back() + d);

  // Points and joint values; θ1 unwrapped from knot to knot.
  double near = 0;
  for (size_t k = 0; k < knots.arcLength.size(); ++k) {
    const Vec2 p = path.pointAt(knots.arcLength[k]);
    knots.point.push_back(p);
    try {
      knots.q.push_back(robot.inverse(p, near));
    } catch (const Error& e) {
      throw Error("knot " + std::to_string(k) + ": " + e.what());
    }
    near = knots.q.back()[0];
  }
  return knots;
}

}  // namespace trajlab
