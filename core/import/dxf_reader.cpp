#include "import/dxf_reader.h"

#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

#include "common/error.h"
#include "common/file_io.h"
#include "common/limits.h"
#include "common/message_text.h"
#include "import/dxf_chain.h"
#include "import/dxf_groups.h"
#include "import/piece_budget.h"

namespace trajlab {
namespace {

// Metres per unit of $INSUNITS 1 to 16 (0: unitless).
std::optional<double> metresPerInsUnit(int code) {
  static const double kMetres[] = {0,    0.0254, 0.3048,  1609.344, 0.001,  0.01,
                                   1,    1000,   2.54e-8, 2.54e-5,  0.9144, 1e-10,
                                   1e-9, 1e-6,   0.1,     10,       100};
  if (code < 0 || code > 16) return {};
  return kMetres[code];
}

// The entities dxflib reports, as parts in the drawing's units, matched to the marks of
// checkDxfGroups in order (dxflib reports the ENTITIES section's entities in file order).
class Collector : public DL_CreationAdapter {
 public:
  Collector(const std::vector<DxfEntityMark>& marks, const std::string& file, PieceBudget& budget)
      : marks_(marks), file_(file), budget_(budget) {}

  std::vector<SubPath> parts;
  int insUnits = 0;

  void setVariableInt(const std::string& key, int value, int) override {
    if (key == "$INSUNITS") insUnits = value;
  }
  void addBlock(const DL_BlockData&) override { inBlock_ = true; }
  void endBlock() override { inBlock_ = false; }

  void addLine(const DL_LineData& d) override {
    if (!begin()) return;
    part_.start = Vec2(d.x1, d.y1);
    line(Vec2(d.x2, d.y2));
    finish();
  }
  void addArc(const DL_ArcData& d) override {
    if (!begin()) return;
    const Vec2 c = planar(Vec2(d.cx, d.cy));
    const double a1 = degToRad(d.angle1), a2 = degToRad(d.angle2);
    const Vec2 from = planar(Vec2(d.cx, d.cy) + d.radius * Vec2(std::cos(a1), std::sin(a1)));
    const Vec2 to = planar(Vec2(d.cx, d.cy) + d.radius * Vec2(std::cos(a2), std::sin(a2)));
    part_.start = from;
    if (std::fmod(std::fmod(d.angle2 - d.angle1, 360) + 360, 360) == 0) {
      // A full turn: two halves.
      arc(2 * c - from, c, !mirrored_);
    }
    arc(to, c, !mirrored_);
    finish();
  }
  void addCircle(const DL_CircleData& d) override {
    if (!begin()) return;
    const Vec2 c = planar(Vec2(d.cx, d.cy)), from = planar(Vec2(d.cx + d.radius, d.cy));
    part_.start = from;
    arc(2 * c - from, c, !mirrored_);
    arc(from, c, !mirrored_);
    finish();
  }
  void addPolyline(const DL_PolylineData& d) override {
    if (!begin()) return;
    if (d.flags & (8 | 16 | 64))
      throw Error(file_ + ": " + mark_->name() + ": a 3D polyline or mesh (flags " +
                  std::to_string(d.flags) + "), which TrajLab does not read");
    closed_ = d.flags & 1;
    vertices_.clear();
    polyline_ = true;
  }
  void addVertex(const DL_VertexData& d) override {
    if (!polyline_) return;
    budget_.take(1, mark_->name());
    vertices_.push_back({planar(Vec2(d.x, d.y)), mirrored_ ? -d.bulge : d.bulge});
  }
  void endEntity() override { endPolyline(); }
  void endSequence() override { endPolyline(); }

 private:
  // Starts the next drawn entity outside blocks: false for those in blocks.
  bool begin() {
    endPolyline();
    if (inBlock_) return false;
    if (next_ >= marks_.size())
      throw Error(file_ + ": dxflib reports more drawn entities than the file holds");
    mark_ = &marks_[next_++];
    part_ = SubPath{};
    part_.where = mark_->name();
    // The entity's plane: (0, 0, 1), or (0, 0, −1) with x mirrored.
    const double* n = getExtrusion()->getDirection();
    mirrored_ = n[2] < 0;
    if (std::abs(n[0]) > 1e-9 || std::abs(n[1]) > 1e-9 || std::abs(std::abs(n[2]) - 1) > 1e-9)
      throw Error(file_ + ": " + mark_->name() + ": its extrusion (" + fmt(n[0]) + ", " +
                  fmt(n[1]) + ", " + fmt(n[2]) +
                  ") is not the z axis: TrajLab reads only "
                  "drawings in the XY plane");
    return true;
  }
  Vec2 planar(const Vec2& p) const { return mirrored_ ? Vec2(-p.x(), p.y()) : p; }
  Vec2 last() const { return part_.pieces.empty() ? part_.start : part_.pieces.back().end; }
  void line(const Vec2& end) {
    if (end == last()) return;
    budget_.take(1, mark_->name());
    part_.pieces.push_back({PathPiece::Kind::Line, end, Vec2::Zero(), true});
  }
  void arc(const Vec2& end, const Vec2& center, bool ccw) {
    budget_.take(1, mark_->name());
    part_.pieces.push_back({PathPiece::Kind::Arc, end, center, ccw});
  }
  // The segment from `from` to `to` with a bulge: a line, or the arc of included angle
  // 4·atan(bulge), its centre on the chord's perpendicular bisector at (1 − b²)/(4b) chords to the
  // left (counter-clockwise for b > 0).
  void bulged(const Vec2& to, double bulge) {
    const Vec2 from = last();
    if (bulge == 0 || to == from) return line(to);
    const Vec2 chord = to - from;
    const Vec2 center =
        (from + to) / 2 + (1 - bulge * bulge) / (4 * bulge) * Vec2(-chord.y(), chord.x());
    arc(to, center, bulge > 0);
  }
  void endPolyline() {
    if (!polyline_) return;
    polyline_ = false;
    if (vertices_.empty()) return;
    part_.start = vertices_[0].first;
    for (std::size_t i = 1; i < vertices_.size(); ++i)
      bulged(vertices_[i].first, vertices_[i - 1].second);
    if (closed_) bulged(vertices_[0].first, vertices_.back().second);
    finish();
  }
  void finish() {
    if (!part_.pieces.empty()) parts.push_back(std::move(part_));
    part_ = SubPath{};
  }

  const std::vector<DxfEntityMark>& marks_;
  const std::string& file_;
  PieceBudget& budget_;
  std::size_t next_ = 0;
  const DxfEntityMark* mark_ = nullptr;
  bool inBlock_ = false, mirrored_ = false;
  bool polyline_ = false, closed_ = false;
  std::vector<std::pair<Vec2, double>> vertices_;  // a polyline's points and bulges
  SubPath part_;
};

}  // namespace

Drawing readDxf(const std::string& path, const ImportOptions& options) {
  const std::string file = printable(path, 200);
  if (!(options.scale >= 0 && std::isfinite(options.scale)))
    throw Error(file + ": the scale " + fmt(options.scale) + " m per unit must be 0 or positive");
  const std::string text = readFile(path);
  const std::vector<DxfEntityMark> marks = checkDxfGroups(text, file);
  PieceBudget budget(file);
  Collector collector(marks, file, budget);
  std::istringstream stream(text);
  DL_Dxf dxf;
  try {
    dxf.in(stream, &collector);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    // dxflib's own failures (a "dxflib" comment too short for its version throws out_of_range).
    throw Error(file + ": dxflib cannot read it (" + e.what() + ")");
  }
  // Metres per drawing unit.
  double scale = options.scale;
  if (scale == 0) {
    const std::optional<double> unit = metresPerInsUnit(collector.insUnits);
    if (!unit)
      throw Error(file + ": $INSUNITS = " + std::to_string(collector.insUnits) +
                  " is not a unit TrajLab reads (0 to 16)");
    scale = *unit == 0 ? 0.001 : *unit;
  }
  // Into metres, each point checked.
  const auto toMetres = [&](const Vec2& p, const std::string& where) {
    const Vec2 m = options.origin + scale * p;
    if (!(std::abs(m.x()) <= limits::kMaxCoordinate && std::abs(m.y()) <= limits::kMaxCoordinate))
      throw Error(file + ": " + where + ": it reaches (" + fmt(m.x()) + ", " + fmt(m.y()) +
                  ") m, beyond the ±" + fmt(limits::kMaxCoordinate) + " m TrajLab takes");
    return m;
  };
  for (SubPath& part : collector.parts) {
    part.start = toMetres(part.start, part.where);
    for (PathPiece& piece : part.pieces) {
      piece.end = toMetres(piece.end, part.where);
      if (piece.kind == PathPiece::Kind::Arc) piece.center = toMetres(piece.center, part.where);
    }
  }
  Drawing drawing;
  drawing.paths = chainParts(std::move(collector.parts), kDxfJoinTolerance);
  if (drawing.paths.empty())
    throw Error(file +
                ": it draws nothing TrajLab follows (a LINE, ARC, CIRCLE, LWPOLYLINE or "
                "POLYLINE in the ENTITIES section)");
  return drawing;
}

}  // namespace trajlab
