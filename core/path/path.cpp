#include "path/path.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"
#include "common/limits.h"

namespace trajlab {

namespace {

// A point beyond ±limits::kMaxCoordinate, each coordinate with the digits that tell it from the
// bound of its sign: "(1000.0000000001, 0)".
std::string beyondCoordinates(const Vec2& p) {
  const auto shown = [](double v) {
    return fmtBeside(v, std::copysign(limits::kMaxCoordinate, v));
  };
  return "(" + shown(p.x()) + ", " + shown(p.y()) + ")";
}

// The angle from `start` along a sweep (signed: > 0 counter-clockwise) of the circle point
// nearest p, within the arc: past its end, the closer end [rad, ≥ 0].
double angleAlongArc(const Vec2& p, const Vec2& center, double start, double sweep) {
  const Vec2 d = p - center;
  double a = std::atan2(d.y(), d.x()) - start;
  const double dir = sweep > 0 ? 1.0 : -1.0;
  a = std::fmod(dir * a, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  const double span = std::abs(sweep);
  if (a > span) a = (a - span < 2 * kPi - a) ? span : 0.0;  // past the end: the closer end
  return a;
}

// A compound path's key for piece i, as messages name it.
std::string pieceKey(std::size_t i) {
  return "path.pieces[" + std::to_string(i) + "]";
}

}  // namespace

Path Path::polyline(std::vector<Vec2> points) {
  // Validate: enough points, all finite, no zero-length segment.
  if (points.size() < 2)
    throw Error("path.points has " + std::to_string(points.size()) +
                " point(s): a polyline needs at least 2");
  if (points.size() > static_cast<size_t>(limits::kMaxPathPoints))
    throw Error("path.points has " + std::to_string(points.size()) + " points, more than the " +
                std::to_string(limits::kMaxPathPoints) + " TrajLab takes");
  for (size_t i = 0; i < points.size(); ++i) {
    if (!(points[i].cwiseAbs().maxCoeff() <= limits::kMaxCoordinate))
      throw Error("path.points[" + std::to_string(i) + "] = " + beyondCoordinates(points[i]) +
                  " must have coordinates within ±" + fmt(limits::kMaxCoordinate) + " m");
    if (i > 0 && points[i] == points[i - 1])
      throw Error("path.points[" + std::to_string(i) + "] = (" + fmt(points[i].x()) + ", " +
                  fmt(points[i].y()) + ") repeats the previous point: segments must have length");
  }
  Path path;
  path.kind_ = Kind::Polyline;
  path.vertices_ = std::move(points);
  path.buildPolyline();
  return path;
}

Path Path::arc(const Vec2& center, double radius, double startAngle, double endAngle, bool ccw) {
  if (!(radius > 0 && radius <= limits::kMaxCoordinate))
    throw Error("path.radius = " + fmtBeside(radius, limits::kMaxCoordinate) +
                " must be positive and at most " + fmtBeside(limits::kMaxCoordinate, radius) +
                " [m]");
  if (!(center.cwiseAbs().maxCoeff() <= limits::kMaxCoordinate))
    throw Error("path.center = " + beyondCoordinates(center) + " must have coordinates within ±" +
                fmt(limits::kMaxCoordinate) + " m");
  for (const auto& [key, angle] :
       {std::pair{"path.start_deg", startAngle}, {"path.end_deg", endAngle}})
    if (!(std::abs(angle) <= degToRad(limits::kMaxAngleDeg)))
      throw Error(std::string(key) + " = " +
                  fmtBeside(radToDeg(angle), std::copysign(limits::kMaxAngleDeg, angle)) +
                  " must lie within ±" + fmt(limits::kMaxAngleDeg) + " [deg]");
  // Sweep modulo one turn, into (0, 2π]: equal start and end angles mean a full circle.
  double sweep = ccw ? endAngle - startAngle : startAngle - endAngle;
  sweep = std::fmod(sweep, 2 * kPi);
  if (sweep <= 0) sweep += 2 * kPi;
  Path path;
  path.kind_ = Kind::Arc;
  path.center_ = center;
  path.radius_ = radius;
  path.start_ = startAngle;
  path.sweep_ = ccw ? sweep : -sweep;
  path.length_ = radius * sweep;
  return path;
}

Path Path::compound(const Vec2& start, std::vector<PathPiece> pieces) {
  // Validate: a piece or more, coordinates bounded, each piece of some length, arcs on circles.
  if (pieces.empty()) throw Error("path.pieces is empty: a compound path needs at least 1 piece");
  if (pieces.size() > static_cast<size_t>(limits::kMaxPathPoints))
    throw Error("path.pieces has " + std::to_string(pieces.size()) + " pieces, more than the " +
                std::to_string(limits::kMaxPathPoints) + " TrajLab takes");
  const auto within = [](const Vec2& p) {
    return p.cwiseAbs().maxCoeff() <= limits::kMaxCoordinate;
  };
  const std::string bound = " must have coordinates within ±" + fmt(limits::kMaxCoordinate) + " m";
  if (!within(start)) throw Error("path.start = " + beyondCoordinates(start) + bound);
  Path path;
  path.kind_ = Kind::Compound;
  path.vertices_.reserve(pieces.size() + 1);
  path.vertices_.push_back(start);
  path.cumulative_.assign(1, 0.0);
  path.circles_.reserve(pieces.size());
  for (size_t i = 0; i < pieces.size(); ++i) {
    const PathPiece& piece = pieces[i];
    const Vec2 from = path.vertices_.back();
    if (!within(piece.end))
      throw Error(pieceKey(i) + ".end = " + beyondCoordinates(piece.end) + bound);
    Circle circle;
    double length = 0;
    if (piece.kind == PathPiece::Kind::Line) {
      if (piece.end == from)
        throw Error(pieceKey(i) + " = a line to (" + fmt(piece.end.x()) + ", " +
                    fmt(piece.end.y()) + ") repeats the previous point: pieces must have length");
      length = (piece.end - from).norm();
    } else {
      if (!within(piece.center))
        throw Error(pieceKey(i) + ".center = " + beyondCoordinates(piece.center) + bound);
      const std::string problem = arcRadiusProblem(from, piece);
      if (!problem.empty()) throw Error(pieceKey(i) + " (an arc): " + problem);
      // The sweep in the arc's direction, into (0, 2π] (end = start: a full turn), as
      // subPathLength measures it.
      const Vec2 a = from - piece.center, b = piece.end - piece.center;
      circle.center = piece.center;
      circle.radius = a.norm();
      circle.start = std::atan2(a.y(), a.x());
      double sweep = std::atan2(b.y(), b.x()) - circle.start;
      if (!piece.ccw) sweep = -sweep;
      sweep = std::fmod(sweep, 2 * kPi);
      if (sweep <= 0) sweep += 2 * kPi;
      circle.sweep = piece.ccw ? sweep : -sweep;
      length = circle.radius * sweep;
    }
    path.circles_.push_back(circle);
    path.vertices_.push_back(piece.end);
    path.cumulative_.push_back(path.cumulative_.back() + length);
  }
  path.length_ = path.cumulative_.back();
  return path;
}

Path Path::freehand(const std::vector<Vec2>& raw, double smoothing) {
  if (!(smoothing >= 0 && smoothing <= limits::kMaxSmoothing))
    throw Error("path.smoothing = " + fmtBeside(smoothing, limits::kMaxSmoothing) +
                " must be from 0 to " + fmtBeside(limits::kMaxSmoothing, smoothing) + " [m]");
  // Drop repeated points (a mouse reports the same pixel many times).
  std::vector<Vec2> points;
  for (const Vec2& p : raw)
    if (points.empty() || p != points.back()) points.push_back(p);
  const Path stroke = polyline(points);

  // Resample evenly by arc length, into no more points than TrajLab takes.
  const double count = std::ceil(stroke.length() / kFreehandSpacing);
  if (!(count < limits::kMaxPathPoints))
    throw Error("path: the freehand stroke is " + fmt(stroke.length()) +
                " m long; resampled every " + fmt(1000 * kFreehandSpacing) + " mm that is " +
                fmt(count + 1) + " points, more than the " +
                std::to_string(limits::kMaxPathPoints) + " TrajLab takes");
  const int n = std::max(1, static_cast<int>(count));
  std::vector<Vec2> even = stroke.sampled(n);

  // Gaussian smoothing over arc length with a window symmetric about each point, so the ends stay.
  std::vector<Vec2> smooth = even;
  const double h = stroke.length() / n;
  if (smoothing > 0) {
    const int reach = static_cast<int>(std::ceil(3 * smoothing / h));
    for (int i = 1; i < n; ++i) {
      const int w = std::min({reach, i, n - i});
      Vec2 sum = Vec2::Zero();
      double weights = 0;
      for (int k = -w; k <= w; ++k) {
        const double d = k * h / smoothing;
        const double weight = std::exp(-0.5 * d * d);
        sum += weight * even[i + k];
        weights += weight;
      }
      smooth[i] = sum / weights;
    }
  }
  Path path = polyline(std::move(smooth));
  path.kind_ = Kind::Freehand;
  return path;
}

void Path::buildPolyline() {
  cumulative_.assign(1, 0.0);
  for (size_t i = 1; i < vertices_.size(); ++i)
    cumulative_.push_back(cumulative_.back() + (vertices_[i] - vertices_[i - 1]).norm());
  length_ = cumulative_.back();
  // The boxes of the vertices up to and from each vertex, for the nodes' before and after.
  const size_t count = vertices_.size();
  std::vector<Extent> prefix(count), suffix(count);
  Extent running;
  for (size_t i = 0; i < count; ++i) {
    running.add(vertices_[i]);
    prefix[i] = running;
  }
  running = Extent{};
  for (size_t i = count; i-- > 0;) {
    running.add(vertices_[i]);
    suffix[i] = running;
  }
  boxes_.clear();
  leaves_.clear();
  buildBoxes(0, static_cast<int>(count) - 1, -1, prefix, suffix);
}

int Path::buildBoxes(int first, int last, int parent, const std::vector<Extent>& prefix,
                     const std::vector<Extent>& suffix) {
  const int index = static_cast<int>(boxes_.size());
  Box box;
  box.first = first;
  box.last = last;
  box.parent = parent;
  for (int i = first; i <= last; ++i) box.extent.add(vertices_[i]);
  // The segments outside: those before `first` lie in the box of vertices 0 … first, those from
  // `last` on in that of vertices last … end.
  if (first > 0) box.before = prefix[first];
  if (last < static_cast<int>(vertices_.size()) - 1) box.after = suffix[last];
  boxes_.push_back(box);
  if (last - first > kLeafSegments) {
    // Whole leaves on each side, the left side the larger half.
    const int leaves = (last - first + kLeafSegments - 1) / kLeafSegments;
    const int middle = first + kLeafSegments * ((leaves + 1) / 2);
    const int left = buildBoxes(first, middle, index, prefix, suffix);
    const int right = buildBoxes(middle, last, index, prefix, suffix);
    boxes_[index].left = left;
    boxes_[index].right = right;
  } else {
    leaves_.push_back(index);
  }
  return index;
}

int Path::segmentAt(double s) const {
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const int i = static_cast<int>(it - cumulative_.begin()) - 1;
  return std::clamp(i, 0, static_cast<int>(vertices_.size()) - 2);
}

int Path::segmentNear(double s, std::size_t& cursor) const {
  // From the cursor's segment to the last one starting at or before s (segmentAt's answer): a few
  // steps for a sequence of nearby s, a binary search for a jump.
  constexpr int kWalk = 16;
  const int last = static_cast<int>(vertices_.size()) - 2;
  int i = static_cast<int>(std::min<std::size_t>(cursor, static_cast<std::size_t>(last)));
  int steps = 0;
  while (i < last && cumulative_[i + 1] <= s && steps < kWalk) ++i, ++steps;
  while (i > 0 && cumulative_[i] > s && steps < kWalk) --i, ++steps;
  if (steps == kWalk) i = segmentAt(s);
  cursor = static_cast<std::size_t>(i);
  return i;
}

Vec2 Path::pointOnSegment(int i, double s) const {
  const double seg = cumulative_[i + 1] - cumulative_[i];
  const double u = (s - cumulative_[i]) / seg;
  if (u >= 1) return vertices_[i + 1];
  return vertices_[i] + u * (vertices_[i + 1] - vertices_[i]);
}

Vec2 Path::pointOnPiece(int i, double s) const {
  const Circle& circle = circles_[i];
  if (circle.radius == 0) return pointOnSegment(i, s);
  const double u = (s - cumulative_[i]) / (cumulative_[i + 1] - cumulative_[i]);
  if (u >= 1) return vertices_[i + 1];
  const double a = circle.start + circle.sweep * u;
  return circle.center + circle.radius * Vec2(std::cos(a), std::sin(a));
}

Vec2 Path::pointAt(double s) const {
  s = std::clamp(s, 0.0, length_);
  if (kind_ == Kind::Arc) {
    const double a = start_ + sweep_ * (s / length_);
    return center_ + radius_ * Vec2(std::cos(a), std::sin(a));
  }
  if (kind_ == Kind::Compound) return pointOnPiece(segmentAt(s), s);
  return pointOnSegment(segmentAt(s), s);
}

Vec2 Path::pointAt(double s, std::size_t& cursor) const {
  if (kind_ == Kind::Arc) return pointAt(s);
  s = std::clamp(s, 0.0, length_);
  if (kind_ == Kind::Compound) return pointOnPiece(segmentNear(s, cursor), s);
  return pointOnSegment(segmentNear(s, cursor), s);
}

Vec2 Path::tangentAt(double s) const {
  s = std::clamp(s, 0.0, length_);
  if (kind_ == Kind::Arc) {
    const double a = start_ + sweep_ * (s / length_);
    const double dir = sweep_ > 0 ? 1.0 : -1.0;
    return dir * Vec2(-std::sin(a), std::cos(a));
  }
  const int i = segmentAt(s);
  if (kind_ == Kind::Compound && circles_[i].radius > 0) {
    const Circle& circle = circles_[i];
    const double u = (s - cumulative_[i]) / (cumulative_[i + 1] - cumulative_[i]);
    const double a = circle.start + circle.sweep * std::min(u, 1.0);
    const double dir = circle.sweep > 0 ? 1.0 : -1.0;
    return dir * Vec2(-std::sin(a), std::cos(a));
  }
  return (vertices_[i + 1] - vertices_[i]).normalized();
}

Path::Nearest Path::nearest(const Vec2& p) const {
  if (kind_ == Kind::Compound) return nearestOnCompound(p);
  return kind_ == Kind::Arc ? nearestOnArc(p) : nearestOnPolyline(p, 0);
}

Path::Nearest Path::nearest(const Vec2& p, const Nearest& previous) const {
  if (kind_ == Kind::Arc) return nearestOnArc(p);
  if (kind_ == Kind::Compound) return nearestOnCompound(p);
  return nearestOnPolyline(p,
                           std::clamp(previous.segment, 0, static_cast<int>(vertices_.size()) - 2));
}

Path::Nearest Path::nearestOnArc(const Vec2& p) const {
  Nearest best;
  best.s = radius_ * angleAlongArc(p, center_, start_, sweep_);
  best.point = pointAt(best.s);
  best.distance = (p - best.point).norm();
  return best;
}

Path::Nearest Path::nearestOnPiece(const Vec2& p, int i) const {
  Nearest near;
  near.segment = i;
  const Circle& circle = circles_[i];
  if (circle.radius > 0) {
    // The circle point nearest p, clamped into the arc.
    near.s = cumulative_[i] +
             circle.radius * angleAlongArc(p, circle.center, circle.start, circle.sweep);
    near.s = std::min(near.s, cumulative_[i + 1]);
    near.point = pointOnPiece(i, near.s);
  } else {
    // The projection on the line, clamped into it.
    const Vec2 a = vertices_[i], ab = vertices_[i + 1] - a;
    const double len2 = ab.squaredNorm();
    const double u = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
    near.point = a + u * ab;
    near.s = cumulative_[i] + u * std::sqrt(len2);
  }
  near.distance = (p - near.point).norm();
  return near;
}

// Every piece in order, the first of equally near ones kept (the first one whatever its
// distance, NaN for a point that is not finite, so that the answer is a point of the path).
Path::Nearest Path::nearestOnCompound(const Vec2& p) const {
  Nearest best = nearestOnPiece(p, 0);
  for (int i = 1; i < static_cast<int>(circles_.size()); ++i) {
    const Nearest near = nearestOnPiece(p, i);
    if (near.distance < best.distance) best = near;
  }
  return best;
}

// The closest projection on a segment, the first such segment on a tie (as a scan of every
// segment in order finds it): the seed's leaf scanned, then the tree climbed from it while a
// segment outside the node reached could be closer, each sibling searched on the way, visiting
// the nearer box first and skipping the boxes that cannot hold a closer point.
Path::Nearest Path::nearestOnPolyline(const Vec2& p, int seed) const {
  Nearest best;
  best.distance = INFINITY;
  bool found = false;  // a segment was considered
  // Projection on segment i; kept when closer, or as close and earlier.
  const auto consider = [&](int i) {
    const Vec2 a = vertices_[i], ab = vertices_[i + 1] - a;
    const double len2 = ab.squaredNorm();
    const double u = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
    const Vec2 q = a + u * ab;
    const double dist = (p - q).norm();
    // The first one considered is kept whatever its distance (NaN for a point that is not
    // finite), so that the answer is always a point of the path.
    if (!found || dist < best.distance || (dist == best.distance && i < best.segment)) {
      found = true;
      best.distance = dist;
      best.point = q;
      best.s = cumulative_[i] + u * std::sqrt(len2);
      best.segment = i;
    }
  };
  // Squared distance from p to a box [m²] (infinite to an empty one); a box is skipped when
  // farther than the best distance by more than rounding can explain.
  const auto boxDistance2 = [&](const Extent& box) {
    return (box.lo - p).cwiseMax(p - box.hi).cwiseMax(0.0).squaredNorm();
  };
  constexpr double kMargin = 1e-9;  // [m]
  const auto skip = [&](double distance2) {
    const double bound = best.distance + kMargin;
    return distance2 > bound * bound;
  };
  // Every segment under a node that may be closer.
  const auto search = [&](int node) {
    struct Visit {
      int box;
      double distance2;  // [m²]
    };
    Visit stack[64];
    int depth = 0;
    stack[depth++] = {node, boxDistance2(boxes_[node].extent)};
    while (depth > 0) {
      const Visit visit = stack[--depth];
      if (skip(visit.distance2)) continue;
      const Box& box = boxes_[visit.box];
      if (box.left >= 0) {
        // The nearer child next, the other after it.
        const Visit left{box.left, boxDistance2(boxes_[box.left].extent)};
        const Visit right{box.right, boxDistance2(boxes_[box.right].extent)};
        const bool leftFirst = left.distance2 <= right.distance2;
        stack[depth++] = leftFirst ? right : left;
        stack[depth++] = leftFirst ? left : right;
        continue;
      }
      for (int i = box.first; i < box.last; ++i) consider(i);
    }
  };
  int node = leaves_[static_cast<size_t>(seed / kLeafSegments)];
  for (int i = boxes_[node].first; i < boxes_[node].last; ++i) consider(i);
  while (boxes_[node].parent >= 0) {
    const Box& box = boxes_[node];
    if (skip(boxDistance2(box.before)) && skip(boxDistance2(box.after))) break;
    const Box& parent = boxes_[box.parent];
    search(parent.left == node ? parent.right : parent.left);
    node = box.parent;
  }
  return best;
}

std::vector<Vec2> Path::sampled(int n) const {
  std::vector<Vec2> points;
  points.reserve(n + 1);
  for (int k = 0; k <= n; ++k) points.push_back(pointAt(length_ * k / n));
  return points;
}

}  // namespace trajlab
