#include "import/svg_outline.h"

#include <cmath>

#include "common/error.h"
#include "common/limits.h"
#include "import/curve_flatten.h"
#include "import/svg_arc.h"

namespace trajlab {
namespace {

using Kind = PathCommand::Kind;

// Builds the sub-paths of one element, piece by piece.
class Outline {
 public:
  Outline(const std::string& where, const SvgOutlineContext& context, std::vector<SubPath>& out)
      : where_(where), context_(context), out_(out) {}

  // Ends the sub-path being built (kept when it has a piece) and starts one at `start` [m].
  void startAt(const Vec2& start) {
    finish();
    check(start);
    current_ = SubPath{};
    current_.start = start;
    current_.where = where_ + (count_ == 0 ? "" : ", subpath " + std::to_string(count_ + 1));
    open_ = true;
  }
  bool open() const { return open_; }
  Vec2 last() const {
    return current_.pieces.empty() ? current_.start : current_.pieces.back().end;
  }

  void line(const Vec2& end) {
    if (end == last()) return;
    add({PathPiece::Kind::Line, end, Vec2::Zero(), true});
  }
  void arc(const Vec2& end, const Vec2& center, bool ccw) {
    if (end == last()) return;
    check(center);
    add({PathPiece::Kind::Arc, end, center, ccw});
  }
  // Lines through `points` (a flattened curve's, after its start).
  void lines(const std::vector<Vec2>& points) {
    for (const Vec2& p : points) line(p);
  }
  void finish() {
    if (open_ && !current_.pieces.empty()) {
      out_.push_back(std::move(current_));
      ++count_;
    }
    open_ = false;
  }

 private:
  void add(const PathPiece& piece) {
    check(piece.end);
    context_.budget->take(1, current_.where);
    current_.pieces.push_back(piece);
  }
  // Every point within the coordinates TrajLab takes.
  void check(const Vec2& p) const {
    const double most = limits::kMaxCoordinate;
    if (!(std::abs(p.x()) <= most && std::abs(p.y()) <= most))
      throw Error(context_.file + ": " + where_ + ": it reaches (" + fmt(p.x()) + ", " +
                  fmt(p.y()) + ") m, beyond the ±" + fmt(most) + " m TrajLab takes");
  }

  const std::string& where_;
  const SvgOutlineContext& context_;
  std::vector<SubPath>& out_;
  SubPath current_;
  bool open_ = false;
  int count_ = 0;  // sub-paths kept so far
};

// The points a flattened curve adds fit in what the budget has left (beyond: refused by take).
std::size_t pointsLeft(const SvgOutlineContext& context) {
  return static_cast<std::size_t>(limits::kMaxPathPoints) - context.budget->used();
}

}  // namespace

void appendOutline(const std::vector<PathCommand>& commands, const Affine& toMetres,
                   const std::string& where, const SvgOutlineContext& context,
                   std::vector<SubPath>& out) {
  Outline outline(where, context, out);
  const double det = toMetres.linear.determinant();
  Vec2 current = Vec2::Zero(), subpathStart = Vec2::Zero();  // user units
  for (const PathCommand& c : commands) {
    if (c.kind == Kind::Move) {
      outline.startAt(toMetres(c.end));
      current = subpathStart = c.end;
      continue;
    }
    // Drawing after a closepath starts a new sub-path where the closed one started.
    if (!outline.open()) outline.startAt(toMetres(current));
    std::vector<Vec2> points;
    switch (c.kind) {
      case Kind::Line:
      case Kind::Close:
        outline.line(toMetres(c.end));
        break;
      case Kind::Cubic:
        flattenCubic(outline.last(), toMetres(c.c1), toMetres(c.c2), toMetres(c.end),
                     context.tolerance, pointsLeft(context), points);
        outline.lines(points);
        break;
      case Kind::Quadratic:
        flattenQuadratic(outline.last(), toMetres(c.c1), toMetres(c.end), context.tolerance,
                         pointsLeft(context), points);
        outline.lines(points);
        break;
      case Kind::Arc: {
        // Zero radii: a line (SVG F.6.2); the same ends: nothing.
        if (c.end == current) break;
        if (c.rx == 0 || c.ry == 0) {
          outline.line(toMetres(c.end));
          break;
        }
        const CenterArc arc =
            arcCenter(current, c.end, c.rx, c.ry, c.rotationDeg, c.largeArc, c.sweep);
        const Eigen::Matrix2d axes = toMetres.linear * arc.axes;
        const double most = largestSingularValue(axes), least = std::abs(axes.determinant()) / most;
        if (most - least <= 1e-9 * most) {
          // A circle in metres: an arc piece, counter-clockwise when the sweep towards +y
          // survives the map's orientation.
          outline.arc(toMetres(c.end), toMetres(arc.center), (arc.sweep > 0) == (det > 0));
        } else {
          flattenEllipticalArc(toMetres(arc.center), axes, arc.theta1, arc.sweep, toMetres(c.end),
                               context.tolerance, pointsLeft(context), points);
          outline.lines(points);
        }
        break;
      }
      case Kind::Move:
        break;
    }
    current = c.end;
    if (c.kind == Kind::Close) {
      outline.finish();
      current = subpathStart;
    }
  }
  outline.finish();
}

}  // namespace trajlab
