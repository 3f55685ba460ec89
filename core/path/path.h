#pragma once
// A Cartesian path for the tool: polyline, circular arc, freehand stroke or compound path (lines
// and arcs end to end, as imported drawings hold), parametrised by arc length s ∈ [0, length()]
// [m]. A value type; copying is cheap enough for GUI edits.

#include <cmath>
#include <cstddef>
#include <vector>

#include "common/vec2.h"
#include "path/path_piece.h"

namespace trajlab {

class Path {
 public:
  enum class Kind { Polyline, Arc, Freehand, Compound };

  // ≥ 2 points, no two consecutive ones equal. A "line" is a 2-point polyline.
  static Path polyline(std::vector<Vec2> points);
  // Circle of `radius` [m] around `center`, from `startAngle` to `endAngle` [rad],
  // counter-clockwise when `ccw`. The sweep is taken modulo one turn into (0, 2π].
  static Path arc(const Vec2& center, double radius, double startAngle, double endAngle, bool ccw);
  // A stroke as drawn with a mouse: resampled every kFreehandSpacing along its arc length, then
  // smoothed by a Gaussian of standard deviation `smoothing` [m] (0: none); the ends stay fixed.
  static Path freehand(const std::vector<Vec2>& raw, double smoothing);
  static constexpr double kFreehandSpacing = 0.002;  // resampling step of freehand strokes [m]
  // Lines and arcs end to end from `start` (1 … limits::kMaxPathPoints pieces, coordinates within
  // ±limits::kMaxCoordinate, no piece of zero length; an arc whose end is its start is a full
  // turn). Throws Error naming the piece ("path.pieces[3]") when an arc's end is not on the circle
  // of its start: their radii may differ by at most kArcRadiusTolerance (arcRadiusProblem).
  static Path compound(const Vec2& start, std::vector<PathPiece> pieces);

  Kind kind() const { return kind_; }
  double length() const { return length_; }  // [m]

  Vec2 pointAt(double s) const;  // s clamped to [0, length()]
  // The same for a sequence of nearby arc lengths (servo samples, knots): `cursor` remembers the
  // segment the last lookup found (start it at 0), so that a lookup walks a few segments instead
  // of searching the whole path. The same point as pointAt(s), bit for bit.
  Vec2 pointAt(double s, std::size_t& cursor) const;
  Vec2 tangentAt(double s) const;  // unit tangent in the direction of travel

  struct Nearest {
    double s = 0;         // arc length of the nearest path point [m]
    Vec2 point;           // the nearest path point
    double distance = 0;  // distance from the query point [m]
    int segment = 0;      // the polyline segment or compound piece it lies on (0 on an arc)
  };
  Nearest nearest(const Vec2& p) const;
  // The same point, found faster when it is near `previous` (the answer for the previous of a
  // sequence of close points): the search starts at its segment and widens only as far as a
  // closer point could lie, so that its cost depends on how far the answer moved, not on the
  // path's length or vertex count. A compound path scans its pieces in both (linear in pieces).
  Nearest nearest(const Vec2& p, const Nearest& previous) const;

  // Polyline and freehand: the (processed) vertices and their arc lengths. Compound: the start
  // and each piece's end (knots mode "vertices" puts a knot at each). Arc: empty.
  const std::vector<Vec2>& vertices() const { return vertices_; }
  const std::vector<double>& vertexArcLengths() const { return cumulative_; }

  // n + 1 points evenly spaced in arc length, for drawing.
  std::vector<Vec2> sampled(int n) const;

 private:
  Path() = default;
  void buildPolyline();
  int segmentAt(double s) const;  // polyline segment containing s (s within [0, length()])
  // The same, walking from segment `cursor` (left at the answer).
  int segmentNear(double s, std::size_t& cursor) const;
  Vec2 pointOnSegment(int i, double s) const;  // polyline: the point at s on segment i
  Nearest nearestOnArc(const Vec2& p) const;
  // Compound: the point at s on piece i, the nearest point on piece i, and on every piece.
  Vec2 pointOnPiece(int i, double s) const;
  Nearest nearestOnPiece(const Vec2& p, int i) const;
  Nearest nearestOnCompound(const Vec2& p) const;
  // Polyline: the nearest point, the search started from the leaf holding segment `seed` (any).
  Nearest nearestOnPolyline(const Vec2& p, int seed) const;

  // nearest() on a polyline: a binary tree of bounding boxes over ranges of consecutive segments.
  // A query starts at the leaf of a segment near the answer and climbs the tree, searching each
  // sibling it passes (skipping the boxes that cannot hold a closer point), until the boxes of
  // every vertex before and after its node's range are all farther than the best point found:
  // then no other segment can be closer.
  struct Extent {
    Vec2 lo = Vec2::Constant(INFINITY), hi = Vec2::Constant(-INFINITY);  // corners [m]; none: empty
    void add(const Vec2& p) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  };
  struct Box {
    Extent extent;              // the box holding the segments' vertices
    Extent before, after;       // the boxes of the path's vertices up to `first`, from `last` on
    int first = 0;              // first segment
    int last = 0;               // one past the last segment
    int left = -1, right = -1;  // child nodes (−1: a leaf, its segments are scanned)
    int parent = -1;            // −1 at the root
  };
  static constexpr int kLeafSegments = 8;  // at most, per leaf: below this a scan is cheaper
  // The node over segments first … last − 1 (first a multiple of kLeafSegments), its children
  // and their leaves, in segment order; `prefix`, `suffix`: the boxes of vertices 0 … i and
  // i … end, for every vertex i.
  int buildBoxes(int first, int last, int parent, const std::vector<Extent>& prefix,
                 const std::vector<Extent>& suffix);
  std::vector<Box> boxes_;   // boxes_[0] is the root
  std::vector<int> leaves_;  // leaves_[k]: the leaf over segments k·kLeafSegments …

  Kind kind_ = Kind::Polyline;
  double length_ = 0;
  std::vector<Vec2> vertices_;
  std::vector<double> cumulative_;  // arc length at each vertex
  Vec2 center_ = Vec2::Zero();
  double radius_ = 0, start_ = 0, sweep_ = 0;  // sweep_ is signed: > 0 counter-clockwise [rad]
  // Compound: each piece's circle (a line: radius 0), from vertices_[i] to vertices_[i + 1].
  struct Circle {
    Vec2 center = Vec2::Zero();               // [m]
    double radius = 0, start = 0, sweep = 0;  // [m], [rad], signed [rad] as the arc's
  };
  std::vector<Circle> circles_;
};

}  // namespace trajlab
