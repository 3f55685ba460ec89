#include "knots/knot_set.h"

#include <algorithm>

#include "knots/knot_stream.h"
#include "path/path.h"
#include "robot/scara.h"

namespace trajlab {

double KnotSet::desiredArcLength(double t) const {
  if (t <= time.front()) return arcLength.front();
  if (t >= time.back()) return arcLength.back();
  const auto it = std::upper_bound(time.begin(), time.end(), t);
  const size_t i = static_cast<size_t>(it - time.begin()) - 1;
  return arcLengthBetween(time[i], time[i + 1], arcLength[i], arcLength[i + 1], t);
}

std::vector<double> knotArcLengths(const Path& path, const KnotSpec& spec) {
  const KnotPlacement placement(path, spec);
  std::vector<double> s;
  s.reserve(static_cast<size_t>(placement.segments()) + 1);
  for (int k = 0; k <= placement.segments(); ++k) s.push_back(placement.arcLength(k));
  return s;
}

namespace {

KnotSet collect(KnotStream& stream) {
  KnotSet knots;
  const size_t count = static_cast<size_t>(stream.segments()) + 1;
  knots.arcLength.reserve(count);
  knots.time.reserve(count);
  knots.point.reserve(count);
  knots.q.reserve(count);
  while (!stream.done()) {
    const Knot k = stream.next();
    knots.arcLength.push_back(k.arcLength);
    knots.time.push_back(k.time);
    knots.point.push_back(k.point);
    knots.q.push_back(k.q);
  }
  return knots;
}

}  // namespace

KnotSet buildKnots(const Path& path, const KnotSpec& spec, const TimingSpec& timing,
                   const Scara& robot) {
  KnotStream stream(path, spec, timing, robot);
  return collect(stream);
}

KnotSet buildKnots(const JointPath& jointPath, const KnotSpec& spec, const TimingSpec& timing) {
  KnotStream stream(jointPath, spec, timing);
  return collect(stream);
}

}  // namespace trajlab
