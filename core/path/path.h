#pragma once
// A Cartesian path for the tool: polyline, circular arc or freehand stroke, parametrised by arc
// length s ∈ [0, length()] [m]. A value type; copying is cheap enough for GUI edits.

#include <vector>

#include "common/vec2.h"

namespace trajlab {

class Path {
 public:
  enum class Kind { Polyline, Arc, Freehand };

  // ≥ 2 points, no two consecutive ones equal. A "line" is a 2-point polyline.
  static Path polyline(std::vector<Vec2> points);
  // Circle of `radius` [m] around `center`, from `startAngle` to `endAngle` [rad],
  // counter-clockwise when `ccw`. The sweep is taken modulo one turn into (0, 2π].
  static Path arc(const Vec2& center, double radius, double startAngle, double endAngle, bool ccw);
  // A stroke as drawn with a mouse: resampled every kFreehandSpacing along its arc length, then
  // smoothed by a Gaussian of standard deviation `smoothing` [m] (0: none); the ends stay fixed.
  static Path freehand(const std::vector<Vec2>& raw, double smoothing);
  static constexpr double kFreehandSpacing = 0.002;  // resampling step of freehand strokes [m]

  Kind kind() const { return kind_; }
  double length() const { return length_; }  // [m]

  Vec2 pointAt(double s) const;    // s clamped to [0, length()]
  Vec2 tangentAt(double s) const;  // unit tangent in the direction of travel

  struct Nearest {
    double s = 0;         // arc length of the nearest path point [m]
    Vec2 point;           // the nearest path point
    double distance = 0;  // distance from the query point [m]
  };
  Nearest nearest(const Vec2& p) const;
  // The same point, found faster when it is near arc length `nearS` [m] (e.g. the answer for the
  // previous of a sequence of close points): the search starts from the path there.
  Nearest nearest(const Vec2& p, double nearS) const;

  // Polyline and freehand: the (processed) vertices and their arc lengths. Arc: empty.
  const std::vector<Vec2>& vertices() const { return vertices_; }
  const std::vector<double>& vertexArcLengths() const { return cumulative_; }

  // n + 1 points evenly spaced in arc length, for drawing.
  std::vector<Vec2> sampled(int n) const;

 private:
  Path() = default;
  void buildPolyline();
  int segmentAt(double s) const;        // polyline segment containing s
  int buildBoxes(int first, int last);  // the tree node over segments first … last − 1
  Nearest nearestOnArc(const Vec2& p) const;
  // Polyline: the nearest point, the search seeded with segment `seed` (any segment).
  Nearest nearestOnPolyline(const Vec2& p, int seed) const;

  // nearest() on a polyline: a binary tree of bounding boxes over ranges of consecutive segments,
  // so that a query visits about log(segments) boxes instead of every segment.
  struct Box {
    Vec2 lo, hi;    // corners of the box holding the segments' vertices [m]
    int first = 0;  // first segment
    int last = 0;   // one past the last segment
    int left = -1;  // child nodes (−1: a leaf, its segments are scanned)
    int right = -1;
  };
  std::vector<Box> boxes_;  // boxes_[0] is the root

  Kind kind_ = Kind::Polyline;
  double length_ = 0;
  std::vector<Vec2> vertices_;
  std::vector<double> cumulative_;  // arc length at each vertex
  Vec2 center_ = Vec2::Zero();
  double radius_ = 0, start_ = 0, sweep_ = 0;  // sweep_ is signed: > 0 counter-clockwise [rad]
};

}  // namespace trajlab
