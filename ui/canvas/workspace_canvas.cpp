#include "canvas/workspace_canvas.h"
#include "shared/method_text.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "project/commands.h"
#include "project/planning.h"
#include "scenario/view_state.h"
#include "shared/display_units.h"
#include "shared/palette.h"

namespace trajlab {

namespace {

constexpr double kCm = 100.0;
constexpr double kHitRadiusPx = 8;
constexpr int kWorkspaceImageSize = 320;  // pixels per side of the reachability image
constexpr int kReachSamples = 64;         // samples per drawn segment checked for reachability

QString cm(double m) {
  return QString::number(m * kCm, 'f', 1);
}
// Grid labels: as few digits as the grid step needs.
QString gridLabel(double m, double step) {
  return QString::number(m * kCm, 'f', step >= 0.01 ? 0 : 1);
}

// Points along the segment a→b, both ends included.
std::vector<Vec2> along(const Vec2& a, const Vec2& b) {
  std::vector<Vec2> points;
  for (int i = 0; i <= kReachSamples; ++i)
    points.push_back(a + (b - a) * (double(i) / kReachSamples));
  return points;
}

double angleOf(const Vec2& v) {
  return std::atan2(v.y(), v.x());
}

// The arc spec's point at angle `deg` [deg].
Vec2 arcPoint(const PathSpec& arc, double deg) {
  const double a = degToRad(deg);
  return arc.center + arc.radius * Vec2(std::cos(a), std::sin(a));
}

}  // namespace

WorkspaceCanvas::WorkspaceCanvas(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(320, 280);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setToolTip(
      tr("Workspace (top view). Wheel: zoom · right/middle drag: pan · F: fit\n"
         "Select tool: drag knots or vertices, Delete removes a vertex"));
  rebuildWorkspaceImage();
}

// --- Inputs ---

void WorkspaceCanvas::setScenario(const Scenario& scenario) {
  const bool robotChanged = scenario.robot.l1 != scenario_.robot.l1 ||
                            scenario.robot.l2 != scenario_.robot.l2 ||
                            scenario.robot.elbow != scenario_.robot.elbow ||
                            scenario.robot.jointLimitsDeg != scenario_.robot.jointLimitsDeg;
  scenario_ = scenario;
  if (robotChanged) rebuildWorkspaceImage();
  update();
}

void WorkspaceCanvas::setPlans(std::shared_ptr<const PlanSet> plans, const QString& error) {
  plans_ = std::move(plans);
  planError_ = error;
  update();
}

void WorkspaceCanvas::setTime(double t) {
  time_ = t;
  update();
}

void WorkspaceCanvas::setTool(Tool tool) {
  cancelDrawing();
  tool_ = tool;
  setCursor(tool == Tool::Select ? Qt::ArrowCursor : Qt::CrossCursor);
  update();
}

void WorkspaceCanvas::setSnap(bool on) {
  snap_ = on;
  update();
}

void WorkspaceCanvas::setErrorGain(double gain) {
  errorGain_ = std::clamp(gain, 1.0, 100.0);
  update();
}

// --- View ---

void WorkspaceCanvas::setView(const Vec2& center, double pxPerM) {
  center_ = center.cwiseMax(Vec2(-kMaxViewCenterM, -kMaxViewCenterM))
                .cwiseMin(Vec2(kMaxViewCenterM, kMaxViewCenterM));
  scale_ = std::clamp(pxPerM, kMinViewScalePxPerM, kMaxViewScalePxPerM);
  autoFit_ = AutoFit::None;
  update();
}

void WorkspaceCanvas::restoreView(const Vec2& center, double pxPerM) {
  setView(center, pxPerM);
  autoFit_ = AutoFit::Restored;
  if (!showsPath()) fitToView();
}

bool WorkspaceCanvas::showsPath() const {
  try {
    const QRectF inside = QRectF(rect()).adjusted(8, 8, -8, -8);
    for (const Vec2& q : scenario_.path.build().sampled(256))
      if (inside.contains(toScreen(q))) return true;
    return false;
  } catch (const std::exception&) {
    return true;  // no valid path: nothing to keep in view
  }
}

void WorkspaceCanvas::fitToView() {
  // The box around the base, the path and the circle the elbow moves on.
  const double l1 = scenario_.robot.l1;
  Vec2 lo(-l1, -l1), hi(l1, l1);
  try {
    for (const Vec2& q : scenario_.path.build().sampled(256)) {
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  } catch (const std::exception&) {
    // No valid path: the elbow circle alone.
  }
  const Vec2 size = (hi - lo) * 1.25;
  center_ = (lo + hi) / 2;
  scale_ = std::max(20.0, std::min(width() / size.x(), height() / size.y()));
  autoFit_ = AutoFit::View;
  update();
}

void WorkspaceCanvas::fitToWorkspace() {
  const double r = Scara(scenario_.robot.params()).outerRadius() * 1.06;
  center_ = Vec2::Zero();
  scale_ = std::max(20.0, std::min(width(), height()) / (2 * r));
  autoFit_ = AutoFit::Workspace;
  update();
}

void WorkspaceCanvas::zoomBy(double factor) {
  setView(center_, scale_ * factor);
}

QPointF WorkspaceCanvas::toScreen(const Vec2& p) const {
  return {width() / 2.0 + (p.x() - center_.x()) * scale_,
          height() / 2.0 - (p.y() - center_.y()) * scale_};
}

Vec2 WorkspaceCanvas::toWorld(const QPointF& p) const {
  return {center_.x() + (p.x() - width() / 2.0) / scale_,
          center_.y() - (p.y() - height() / 2.0) / scale_};
}

double WorkspaceCanvas::gridStep() const {
  // The smallest of 1, 2, 5 × 10^k cm whose lines are at least 14 px apart.
  for (double step : {0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5})
    if (step * scale_ >= 14) return step;
  return 1.0;
}

void WorkspaceCanvas::resizeEvent(QResizeEvent*) {
  if (autoFit_ == AutoFit::View) fitToView();
  if (autoFit_ == AutoFit::Workspace) fitToWorkspace();
  if (autoFit_ == AutoFit::Restored && !showsPath()) fitToView();
}

// Classifies a square around the base with the core's own reachability test.
void WorkspaceCanvas::rebuildWorkspaceImage() {
  const Scara robot(scenario_.robot.params());
  workspaceHalfSize_ = robot.outerRadius() * 1.02;
  const double inner = robot.innerRadius(), outer = robot.outerRadius();
  workspaceImage_ =
      QImage(kWorkspaceImageSize, kWorkspaceImageSize, QImage::Format_ARGB32_Premultiplied);
  const QRgb reachable = qPremultiply(qRgba(214, 232, 248, 255));
  const QRgb limited = qPremultiply(qRgba(236, 222, 200, 255));
  for (int row = 0; row < kWorkspaceImageSize; ++row) {
    auto* line = reinterpret_cast<QRgb*>(workspaceImage_.scanLine(row));
    for (int col = 0; col < kWorkspaceImageSize; ++col) {
      const Vec2 p((col + 0.5) / kWorkspaceImageSize * 2 * workspaceHalfSize_ - workspaceHalfSize_,
                   workspaceHalfSize_ - (row + 0.5) / kWorkspaceImageSize * 2 * workspaceHalfSize_);
      const double r = p.norm();
      if (r > outer || r < inner)
        line[col] = 0;
      else
        line[col] = robot.reachable(p) ? reachable : limited;
    }
  }
}

// --- Painting ---

void WorkspaceCanvas::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), QColor(250, 250, 252));
  paintWorkspace(p);
  paintGrid(p);
  paintBase(p);
  paintPath(p);
  paintToolPaths(p);
  paintKnots(p);
  paintArm(p);
  paintHandles(p);
  paintDrawing(p);
  paintOverlayText(p);
}

void WorkspaceCanvas::paintWorkspace(QPainter& p) const {
  const QPointF topLeft = toScreen(Vec2(-workspaceHalfSize_, workspaceHalfSize_));
  const double side = 2 * workspaceHalfSize_ * scale_;
  p.save();
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  p.drawImage(QRectF(topLeft, QSizeF(side, side)), workspaceImage_);
  p.restore();
  // Annulus boundaries.
  const Scara robot(scenario_.robot.params());
  p.setPen(QPen(QColor(70, 110, 160), 1.2));
  p.setBrush(Qt::NoBrush);
  const QPointF c = toScreen(Vec2::Zero());
  for (double r : {robot.innerRadius(), robot.outerRadius()})
    if (r > 0) p.drawEllipse(c, r * scale_, r * scale_);
}

void WorkspaceCanvas::paintGrid(QPainter& p) const {
  const double step = gridStep();
  const Vec2 lo = toWorld(QPointF(0, height())), hi = toWorld(QPointF(width(), 0));
  const QPen minor(QColor(0, 0, 0, snap_ ? 30 : 16), 0), major(QColor(0, 0, 0, 40), 0);
  p.setFont(QFont(font().family(), std::max(7, font().pointSize() - 2)));
  // Vertical then horizontal lines; every fifth is major and labelled in cm.
  // The loop counts lines, not coordinates, and stops at what the widget can show: far from the
  // origin k + 1 == k in double, and a coordinate loop would never end.
  const int maxLines = std::max(width(), height()) / 4 + 2;
  for (int axis = 0; axis < 2; ++axis) {
    const double from = std::ceil((axis == 0 ? lo.x() : lo.y()) / step);
    const double to = std::floor((axis == 0 ? hi.x() : hi.y()) / step);
    if (!(to - from < maxLines)) continue;  // also when not finite
    for (int i = 0; i <= static_cast<int>(to - from); ++i) {
      const double k = from + i;
      const double v = k * step;
      const bool isMajor = std::fmod(std::abs(k), 5.0) < 0.5;
      p.setPen(isMajor ? major : minor);
      if (axis == 0) {
        const double x = toScreen(Vec2(v, 0)).x();
        p.drawLine(QPointF(x, 0), QPointF(x, height()));
        if (isMajor) {
          p.setPen(QColor(110, 110, 120));
          p.drawText(QPointF(x + 2, height() - 4), gridLabel(v, step));
        }
      } else {
        const double y = toScreen(Vec2(0, v)).y();
        p.drawLine(QPointF(0, y), QPointF(width(), y));
        if (isMajor) {
          p.setPen(QColor(110, 110, 120));
          p.drawText(QPointF(3, y - 2), gridLabel(v, step));
        }
      }
    }
  }
}

void WorkspaceCanvas::paintBase(QPainter& p) const {
  const QPointF c = toScreen(Vec2::Zero());
  const double r = std::max(6.0, 0.03 * scale_);
  p.setPen(QPen(QColor(60, 60, 70), 1.2));
  p.setBrush(QBrush(QColor(120, 125, 135), Qt::BDiagPattern));
  p.drawRect(QRectF(c.x() - r, c.y() - r, 2 * r, 2 * r));
  // Base frame axes: x (red) and y (green), 8 cm.
  const double a = 0.08 * scale_;
  p.setPen(QPen(QColor(200, 40, 40), 1.5));
  p.drawLine(c, c + QPointF(a, 0));
  p.setPen(QPen(QColor(30, 150, 60), 1.5));
  p.drawLine(c, c - QPointF(0, a));
  p.setPen(QColor(60, 60, 70));
  p.drawText(c + QPointF(a + 3, 4), "x");
  p.drawText(c - QPointF(4, a + 4), "y");
}

void WorkspaceCanvas::paintPath(QPainter& p) const {
  try {
    const Path path = scenario_.path.build();
    QPolygonF line;
    for (const Vec2& q : path.sampled(std::max(2, static_cast<int>(path.length() * scale_ / 2))))
      line << toScreen(q);
    p.setPen(QPen(QColor(30, 30, 30), 1.6, planError_.isEmpty() ? Qt::SolidLine : Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    p.drawPolyline(line);
  } catch (const std::exception&) {
    // A degenerate path (being edited) is not drawn; the planner's message says why.
  }
}

// Tool path of each shown method, its deviation from the desired point magnified: p_d + k·(p −
// p_d).
void WorkspaceCanvas::paintToolPaths(QPainter& p) const {
  if (!plans_) return;
  auto draw = [&](const PlanResult& result, double width) {
    const auto& samples = result.samples;
    const size_t stride = std::max<size_t>(1, samples.size() / 3000);
    QPolygonF line;
    for (size_t i = 0; i < samples.size(); i += stride) {
      const Sample& s = samples[i];
      line << toScreen(s.desired + errorGain_ * (s.tool - s.desired));
    }
    const Sample& last = samples.back();
    line << toScreen(last.desired + errorGain_ * (last.tool - last.desired));
    p.setPen(QPen(methodColor(result.settings.method), width));
    p.drawPolyline(line);
  };
  for (const MethodOutcome& o : plans_->overlays)
    if (o.result) draw(*o.result, 1.4);
  draw(plans_->main, 2.2);
}

QFont WorkspaceCanvas::knotFont() const {
  return QFont(font().family(), std::max(7, font().pointSize() - 1));
}

// The knot labels: beside each knot on the side of the path away from the knots' centroid
// (outside a curve), moved inside the widget. Every k-th knot in view is labelled, k the smallest
// of 1, 2, 5, 10, 20, 50… that spaces the labels by at least a label on average, and always the
// first and the last; a label that would still meet one already placed (a curve folding back) tries
// the other side of the path, else it is left out. The first and last are placed first (the last
// on the other side when it would meet the first, as on a closed path).
std::vector<WorkspaceCanvas::KnotLabel> WorkspaceCanvas::knotLabels() const {
  std::vector<KnotLabel> labels;
  if (!plans_) return labels;
  const KnotSet& knots = plans_->prepared.knots;
  const Path& path = plans_->prepared.path;
  const int n = knots.segments();
  if (n < 0 || knots.point.empty()) return labels;
  const QFontMetricsF fm(knotFont());
  const QRectF inside = QRectF(rect()).adjusted(2, 2, -2, -2);
  Vec2 centroid = Vec2::Zero();
  for (const Vec2& q : knots.point) centroid += q / static_cast<double>(knots.point.size());
  const auto boxOf = [&](int k, bool otherSide) {
    const QPointF c = toScreen(knots.point[k]);
    const Vec2 t = path.tangentAt(knots.arcLength[k]);
    Vec2 side(-t.y(), t.x());
    if (side.dot(knots.point[k] - centroid) < -1e-9) side = -side;
    if (otherSide) side = -side;
    const QPointF normal(side.x(), -side.y());  // screen y points down
    const QString text = QString("P%1").arg(k);
    const QSizeF size(fm.horizontalAdvance(text) + 4, fm.height());
    QRectF box(QPointF(), size);
    // Clear of the dot (radius 4.5): the box's half extent along the normal, and a little more.
    const double half =
        0.5 * (std::abs(normal.x()) * size.width() + std::abs(normal.y()) * size.height());
    box.moveCenter(c + normal * (7.0 + half));
    // Inside the widget (a box wider than the widget keeps its left edge in).
    box.moveLeft(std::max(inside.left(), std::min(box.left(), inside.right() - box.width())));
    box.moveTop(std::max(inside.top(), std::min(box.top(), inside.bottom() - box.height())));
    return box;
  };

  // The knots in view and their mean spacing on screen.
  std::vector<int> visible;
  double length = 0;
  for (int k = 0; k <= n; ++k) {
    if (!rect().contains(toScreen(knots.point[k]).toPoint())) continue;
    if (!visible.empty() && visible.back() == k - 1)
      length += QLineF(toScreen(knots.point[k - 1]), toScreen(knots.point[k])).length();
    visible.push_back(k);
  }
  if (visible.empty()) return labels;
  const double spacing = length / std::max<std::size_t>(1, visible.size() - 1);
  const double extent = fm.horizontalAdvance(QString("P%1").arg(n)) + 6;
  int stride = 1, mantissa = 1, decade = 1;  // stride = mantissa · decade: 1, 2, 5, 10, 20, 50…
  while (stride * spacing < extent && stride < n) {
    if (mantissa == 5) decade *= 10;
    mantissa = mantissa == 1 ? 2 : (mantissa == 2 ? 5 : 1);
    stride = mantissa * decade;
  }
  // Placed in order: the first and last in view, then every stride-th.
  std::vector<int> order{visible.front()};
  if (visible.back() != visible.front()) order.push_back(visible.back());
  for (int k : visible)
    if (k % stride == 0 && k != visible.front() && k != visible.back()) order.push_back(k);
  const auto meets = [&](const QRectF& box) {
    return std::any_of(labels.begin(), labels.end(),
                       [&](const KnotLabel& l) { return l.box.intersects(box); });
  };
  for (int k : order) {
    const bool end = k == visible.front() || k == visible.back();
    QRectF box = boxOf(k, false);
    if (meets(box)) box = boxOf(k, true);
    if (meets(box) && !end) continue;
    labels.push_back({k, box});
  }
  std::sort(labels.begin(), labels.end(),
            [](const KnotLabel& a, const KnotLabel& b) { return a.knot < b.knot; });
  return labels;
}

void WorkspaceCanvas::paintKnots(QPainter& p) const {
  if (!plans_) return;
  const KnotSet& knots = plans_->prepared.knots;
  p.setFont(knotFont());
  const int n = knots.segments();
  // Knots closer on screen than a dot to the last one drawn are skipped: a file may have 100 000
  // knots.
  QPointF lastDot(1e9, 1e9);
  for (int k = 0; k <= n; ++k) {
    const QPointF c = toScreen(knots.point[k]);
    const bool highlighted =
        hover_ == Handle{Handle::Knot, k} || selected_ == Handle{Handle::Knot, k};
    if (!highlighted && k != n && QLineF(c, lastDot).length() < 6) continue;
    lastDot = c;
    p.setPen(QPen(QColor(20, 20, 20), highlighted ? 2.0 : 1.2));
    p.setBrush(highlighted ? QColor(255, 210, 80) : QColor(255, 255, 255));
    p.drawEllipse(c, 4.5, 4.5);
  }
  p.setPen(QColor(20, 20, 20));
  for (const KnotLabel& label : knotLabels())
    p.drawText(label.box, Qt::AlignCenter, QString("P%1").arg(label.knot));
}

void WorkspaceCanvas::paintArm(QPainter& p) const {
  if (!plans_ || plans_->main.trajectory.empty()) return;
  const PlanResult& main = plans_->main;
  const double t = std::clamp(time_, main.trajectory.startTime(), main.trajectory.endTime());
  const Joints q = main.trajectory.at(t).q;
  const Scara& robot = plans_->prepared.robot;
  const Vec2 elbow = robot.params().l1 * Vec2(std::cos(q[0]), std::sin(q[0]));
  const Vec2 tool = robot.forward(q);
  const QPointF b = toScreen(Vec2::Zero()), e = toScreen(elbow), w = toScreen(tool);
  const double width = std::clamp(0.035 * scale_, 5.0, 40.0);
  QPen link(QColor(55, 65, 85, 150), width, Qt::SolidLine, Qt::RoundCap);
  p.setPen(link);
  p.drawLine(b, e);
  link.setWidthF(width * 0.8);
  p.setPen(link);
  p.drawLine(e, w);
  p.setPen(QPen(QColor(30, 30, 40), 1.5));
  p.setBrush(QColor(240, 240, 245));
  p.drawEllipse(b, width * 0.45, width * 0.45);
  p.drawEllipse(e, width * 0.4, width * 0.4);
  // The desired point p_d(t) (cross) and the tool (dot): the time-synchronous error, unmagnified.
  const KnotSet& knots = plans_->prepared.knots;
  const QPointF d = toScreen(plans_->prepared.path.pointAt(knots.desiredArcLength(t)));
  p.setPen(QPen(QColor(200, 0, 0), 1.5));
  p.drawLine(d - QPointF(6, 6), d + QPointF(6, 6));
  p.drawLine(d - QPointF(6, -6), d + QPointF(6, -6));
  p.setBrush(methodColor(main.settings.method));
  p.setPen(QPen(Qt::white, 1.2));
  p.drawEllipse(w, 4, 4);
}

void WorkspaceCanvas::paintHandles(QPainter& p) const {
  if (tool_ != Tool::Select) return;
  for (Handle::Kind kind : {Handle::Vertex, Handle::ArcCenter, Handle::ArcStart, Handle::ArcEnd}) {
    const auto points = handlePoints(kind);
    QPointF last(1e9, 1e9);  // handles closer than this on screen to the last one are skipped
    for (int i = 0; i < static_cast<int>(points.size()); ++i) {
      const QPointF c = toScreen(points[i]);
      const bool highlighted = hover_ == Handle{kind, i} || selected_ == Handle{kind, i};
      if (!highlighted && QLineF(c, last).length() < 6) continue;
      last = c;
      p.setPen(QPen(QColor(20, 70, 160), highlighted ? 2.0 : 1.2));
      p.setBrush(highlighted ? QColor(120, 180, 255) : QColor(220, 235, 255));
      if (kind == Handle::ArcCenter) {
        p.drawEllipse(c, 5, 5);
        p.drawLine(c - QPointF(8, 0), c + QPointF(8, 0));
        p.drawLine(c - QPointF(0, 8), c + QPointF(0, 8));
      } else {
        p.drawRect(QRectF(c.x() - 4, c.y() - 4, 8, 8));
      }
    }
  }
}

// The path being drawn, from the placed points to the cursor.
void WorkspaceCanvas::paintDrawing(QPainter& p) const {
  if (!drawing_.empty()) {
    p.setPen(QPen(QColor(0, 110, 220), 1.6, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    if (tool_ == Tool::Arc) {
      const Vec2 c = drawing_[0];
      p.drawEllipse(toScreen(c), 3, 3);
      if (drawing_.size() >= 2) {
        const double r = (drawing_[1] - c).norm();
        const double a0 = angleOf(drawing_[1] - c);
        QPolygonF arc;
        for (int i = 0; i <= 128; ++i) {
          const double a = a0 + arcSweep_ * i / 128;
          arc << toScreen(c + r * Vec2(std::cos(a), std::sin(a)));
        }
        p.drawPolyline(arc);
      } else {
        p.drawLine(toScreen(c), toScreen(cursorWorld_));
      }
    } else {
      QPolygonF line;
      for (const Vec2& q : drawing_) line << toScreen(q);
      if (tool_ != Tool::Freehand && cursorInside_) line << toScreen(snapped(cursorWorld_));
      p.drawPolyline(line);
      for (const Vec2& q : drawing_) p.drawEllipse(toScreen(q), 2.5, 2.5);
    }
  }
  // Refusal at the cursor.
  if (!refusal_.isEmpty()) {
    p.setPen(QPen(QColor(190, 0, 30), 2));
    p.drawLine(refusalAt_ - QPointF(6, 6), refusalAt_ + QPointF(6, 6));
    p.drawLine(refusalAt_ - QPointF(6, -6), refusalAt_ + QPointF(6, -6));
    const QFontMetrics fm(font());
    QRectF box = fm.boundingRect(QRect(0, 0, 320, 200), Qt::TextWordWrap, refusal_);
    box.adjust(-5, -3, 5, 3);
    box.moveTopLeft(refusalAt_ + QPointF(12, 10));
    if (box.right() > width()) box.moveRight(refusalAt_.x() - 12);
    if (box.bottom() > height()) box.moveBottom(refusalAt_.y() - 10);
    box.moveLeft(std::clamp(box.left(), 4.0, std::max(4.0, width() - box.width() - 4)));
    p.setPen(QColor(190, 0, 30));
    p.setBrush(QColor(255, 240, 242, 235));
    p.drawRoundedRect(box, 3, 3);
    p.drawText(box.adjusted(5, 3, -5, -3), Qt::TextWordWrap, refusal_);
  }
}

void WorkspaceCanvas::paintOverlayText(QPainter& p) const {
  const QFontMetrics fm(font());
  double top = 8;  // the legend goes below the banner
  // The planner's complaint, while the last valid result stays on screen.
  if (!planError_.isEmpty()) {
    const QString text = tr("Not planned: %1").arg(planError_);
    QRectF box(0, 0, std::min(width() - 20, 520), 0);
    box = fm.boundingRect(box.toRect(), Qt::TextWordWrap, text);
    box.adjust(-6, -4, 6, 4);
    box.moveCenter(QPointF(width() / 2.0, 0));
    box.moveTop(8);
    p.setPen(QColor(176, 0, 32));
    p.setBrush(QColor(253, 236, 238, 240));
    p.drawRoundedRect(box, 3, 3);
    p.drawText(box.adjusted(6, 4, -6, -4), Qt::TextWordWrap, text);
    top = box.bottom() + 6;
  }
  // Legend: which tool path is which, and the magnification.
  if (plans_) {
    std::vector<std::pair<Method, bool>> rows{{plans_->main.settings.method, true}};
    for (const MethodOutcome& o : plans_->overlays)
      if (o.result) rows.push_back({o.method, false});
    const int lineH = fm.height() + 2;
    const QString title = tr("Tool path, error ×%1").arg(errorGain_, 0, 'g', 3);
    int w = fm.horizontalAdvance(title);
    for (auto& [m, main] : rows) {
      w = std::max(w, 28 + fm.horizontalAdvance(methodName(m)));
    }
    const QRectF box(8, top, w + 16, lineH * (rows.size() + 1) + 8);
    p.setPen(QColor(200, 200, 205));
    p.setBrush(QColor(255, 255, 255, 225));
    p.drawRoundedRect(box, 3, 3);
    p.setPen(QColor(40, 40, 40));
    p.drawText(QPointF(box.left() + 8, box.top() + 4 + fm.ascent()), title);
    for (size_t i = 0; i < rows.size(); ++i) {
      const double y = box.top() + 4 + lineH * (i + 1) + fm.ascent();
      p.setPen(QPen(methodColor(rows[i].first), rows[i].second ? 2.5 : 1.5));
      p.drawLine(QPointF(box.left() + 8, y - fm.ascent() / 2.0 + 1),
                 QPointF(box.left() + 28, y - fm.ascent() / 2.0 + 1));
      p.setPen(QColor(40, 40, 40));
      QFont f = font();
      f.setBold(rows[i].second);
      p.setFont(f);
      p.drawText(QPointF(box.left() + 34, y), methodName(rows[i].first));
      p.setFont(font());
    }
  }
  // Scale bar, bottom right.
  const double bar = gridStep() * 5;
  const QPointF end(width() - 16, height() - 24);
  p.setPen(QPen(QColor(40, 40, 40), 2));
  p.drawLine(end - QPointF(bar * scale_, 0), end);
  p.drawText(QRectF(end.x() - bar * scale_, end.y() + 2, bar * scale_, fm.height()),
             Qt::AlignCenter, tr("%1 cm").arg(bar * kCm));
  // Snap indicator.
  if (snap_)
    p.drawText(QPointF(width() - 16 - bar * scale_ - 90, end.y() + 4 + fm.ascent() / 2.0),
               tr("snap %1 cm").arg(gridStep() * kCm));
}

// --- Editing helpers ---

Vec2 WorkspaceCanvas::snapped(const Vec2& p) const {
  if (!snap_) return p;
  const double step = gridStep();
  return {std::round(p.x() / step) * step, std::round(p.y() / step) * step};
}

QString WorkspaceCanvas::whyUnreachable(const Vec2& p) const {
  return inDisplayUnits(Scara(scenario_.robot.params()).unreachableReason(p));
}

QString WorkspaceCanvas::whyUnreachableAlong(const std::vector<Vec2>& points) const {
  const Scara robot(scenario_.robot.params());
  for (const Vec2& q : points) {
    const std::string reason = robot.unreachableReason(q);
    if (!reason.empty())
      return tr("the path would pass (%1, %2) cm: %3")
          .arg(cm(q.x()), cm(q.y()), inDisplayUnits(reason));
  }
  return {};
}

std::vector<Vec2> WorkspaceCanvas::handlePoints(Handle::Kind kind) const {
  const PathSpec& path = scenario_.path;
  switch (kind) {
    case Handle::Knot:
      return plans_ ? plans_->prepared.knots.point : std::vector<Vec2>{};
    case Handle::Vertex:
      return path.type == PathSpec::Type::Polyline ? path.points : std::vector<Vec2>{};
    case Handle::ArcCenter:
      return path.type == PathSpec::Type::Arc ? std::vector<Vec2>{path.center}
                                              : std::vector<Vec2>{};
    case Handle::ArcStart:
      return path.type == PathSpec::Type::Arc ? std::vector<Vec2>{arcPoint(path, path.startDeg)}
                                              : std::vector<Vec2>{};
    case Handle::ArcEnd:
      return path.type == PathSpec::Type::Arc ? std::vector<Vec2>{arcPoint(path, path.endDeg)}
                                              : std::vector<Vec2>{};
    case Handle::None:
      break;
  }
  return {};
}

// The path's own handles first (they define it), then the knots.
WorkspaceCanvas::Handle WorkspaceCanvas::handleAt(const QPointF& screen) const {
  for (Handle::Kind kind :
       {Handle::Vertex, Handle::ArcCenter, Handle::ArcStart, Handle::ArcEnd, Handle::Knot}) {
    const auto points = handlePoints(kind);
    for (int i = 0; i < static_cast<int>(points.size()); ++i)
      if (QLineF(toScreen(points[i]), screen).length() <= kHitRadiusPx) return {kind, i};
  }
  return {};
}

void WorkspaceCanvas::refuse(const QString& reason, const QPointF& at) {
  refusal_ = reason;
  refusalAt_ = at;
  emit message(reason);
  update();
}

void WorkspaceCanvas::emitPath(const PathSpec& path, const QString& text, const QString& name) {
  Scenario s = scenario_;
  s.path = path;
  s.name = name.toStdString();  // a new path is a new scenario, no longer the old one's name
  // Lines, arcs and strokes are divided by n and s; vertex knots only make sense on polylines.
  if (path.type != PathSpec::Type::Polyline || path.points.size() == 2)
    s.knots.mode = KnotSpec::Mode::Segments;
  emit edited(s, text, {});
}

// Moves the dragged handle to p (already snapped and reachable).
void WorkspaceCanvas::dragHandleTo(const Vec2& p) {
  Scenario s = scenario_;
  QString text;
  const QString key = ScenarioEditCommand::gestureKey(QString("drag%1").arg(dragSerial_));
  switch (dragging_.kind) {
    case Handle::Vertex:
      s.path.points[dragging_.index] = p;
      text = tr("Move vertex %1").arg(dragging_.index);
      break;
    case Handle::ArcCenter:
      s.path.center = p;
      text = tr("Move arc");
      break;
    case Handle::ArcStart:
    case Handle::ArcEnd: {
      const double deg = radToDeg(angleOf(p - s.path.center));
      (dragging_.kind == Handle::ArcStart ? s.path.startDeg : s.path.endDeg) = deg;
      text = dragging_.kind == Handle::ArcStart ? tr("Move arc start") : tr("Move arc end");
      break;
    }
    case Handle::Knot: {
      // A knot placed by n and s moves by turning the path into the polyline of the knots (the
      // taught points), with one knot at each vertex; on such a path it is a vertex drag.
      const KnotSet& knots = plans_->prepared.knots;
      s.path = PathSpec{};
      s.path.type = PathSpec::Type::Polyline;
      s.path.points = knots.point;
      s.path.points[dragging_.index] = p;
      s.knots.mode = KnotSpec::Mode::Vertices;
      text = tr("Move knot P%1").arg(dragging_.index);
      emit message(
          tr("Knot P%1 moved: the path is now the polyline through the knots, with a knot at "
             "every vertex (undo with Ctrl+Z)")
              .arg(dragging_.index));
      dragging_.kind = Handle::Vertex;
      break;
    }
    case Handle::None:
      return;
  }
  // The whole edited path must stay reachable.
  try {
    const Path path = s.path.build();
    const QString why = whyUnreachableAlong(path.sampled(kReachSamples * 4));
    if (!why.isEmpty()) return refuse(why, toScreen(p));
  } catch (const std::exception& e) {
    return refuse(inDisplayUnits(e.what()), toScreen(p));
  }
  emit edited(s, text, key);
}

void WorkspaceCanvas::deleteSelection() {
  if (selected_.kind == Handle::Vertex) {
    if (scenario_.path.points.size() <= 2)
      return emit message(tr("A path needs at least two vertices"));
    Scenario s = scenario_;
    s.path.points.erase(s.path.points.begin() + selected_.index);
    selected_ = {};
    emit edited(s, tr("Delete vertex"), {});
  } else if (selected_.kind == Handle::Knot) {
    emit message(
        tr("Knots are placed by n and s: lower n to remove knots, or drag a knot to make the "
           "knots the path's vertices"));
  }
}

void WorkspaceCanvas::selectVertex(int index) {
  const bool exists = index >= 0 && index < static_cast<int>(handlePoints(Handle::Vertex).size());
  selected_ = exists ? Handle{Handle::Vertex, index} : Handle{};
  update();
}

void WorkspaceCanvas::cancelDrawing() {
  drawing_.clear();
  arcSweep_ = 0;
  refusal_.clear();
  dragging_ = {};
  panning_ = false;
  update();
}

void WorkspaceCanvas::finishPolyline() {
  if (drawing_.size() >= 2) {
    PathSpec path;
    path.type = PathSpec::Type::Polyline;
    path.points = drawing_;
    drawing_.clear();
    emitPath(path, tr("Draw polyline (%1 points)").arg(path.points.size()), tr("Drawn polyline"));
  }
  cancelDrawing();
}

void WorkspaceCanvas::updateCursorText(const QPointF& screen) {
  cursorWorld_ = toWorld(screen);
  const Vec2 p = snapped(cursorWorld_);
  QString text = tr("x = %1 cm, y = %2 cm").arg(cm(p.x()), cm(p.y()));
  const QString why = whyUnreachable(p);
  if (!why.isEmpty()) text += tr(" — unreachable: %1").arg(why);
  emit cursorMoved(text);
}

// --- Mouse and keys ---

void WorkspaceCanvas::mousePressEvent(QMouseEvent* event) {
  setFocus();
  lastMouse_ = event->position();
  refusal_.clear();
  if (event->button() == Qt::RightButton || event->button() == Qt::MiddleButton) {
    panning_ = true;
    setCursor(Qt::ClosedHandCursor);
    return;
  }
  if (event->button() != Qt::LeftButton) return;
  const Vec2 p = snapped(toWorld(event->position()));
  const QString why = whyUnreachable(p);
  switch (tool_) {
    case Tool::Select:
      selected_ = dragging_ = handleAt(event->position());
      emit vertexSelected(selected_.kind == Handle::Vertex ? selected_.index : -1);
      ++dragSerial_;
      panning_ = dragging_.kind == Handle::None;
      break;
    case Tool::Line:
    case Tool::Freehand:
      if (!why.isEmpty()) return refuse(why, event->position());
      drawing_ = {p};
      break;
    case Tool::Polyline:
      if (!why.isEmpty()) return refuse(why, event->position());
      if (!drawing_.empty()) {
        if ((p - drawing_.back()).norm() < 1e-6) return;
        const QString alongWhy = whyUnreachableAlong(along(drawing_.back(), p));
        if (!alongWhy.isEmpty()) return refuse(alongWhy, event->position());
      }
      drawing_.push_back(p);
      break;
    case Tool::Arc:
      if (drawing_.empty()) {
        drawing_ = {p};  // the centre need not be reachable
      } else if (drawing_.size() == 1) {
        if (!why.isEmpty()) return refuse(why, event->position());
        if ((p - drawing_[0]).norm() * scale_ < 3) return;
        drawing_.push_back(p);
        arcSweep_ = 0;
      } else {
        PathSpec arc;
        arc.type = PathSpec::Type::Arc;
        arc.center = drawing_[0];
        arc.radius = (drawing_[1] - drawing_[0]).norm();
        arc.startDeg = radToDeg(angleOf(drawing_[1] - drawing_[0]));
        arc.endDeg = arc.startDeg + radToDeg(arcSweep_);
        arc.ccw = arcSweep_ > 0;
        if (std::abs(arcSweep_) < 1e-3)
          return refuse(tr("Move around the centre to sweep the arc"), event->position());
        try {
          const QString alongWhy = whyUnreachableAlong(arc.build().sampled(kReachSamples * 2));
          if (!alongWhy.isEmpty()) return refuse(alongWhy, event->position());
        } catch (const std::exception& e) {
          return refuse(inDisplayUnits(e.what()), event->position());
        }
        cancelDrawing();
        emitPath(arc, tr("Draw arc"), tr("Drawn arc"));
      }
      break;
  }
  update();
}

void WorkspaceCanvas::mouseMoveEvent(QMouseEvent* event) {
  const QPointF pos = event->position();
  cursorInside_ = true;
  updateCursorText(pos);
  if (panning_) {
    const QPointF d = pos - lastMouse_;
    setView(center_ - Vec2(d.x(), -d.y()) / scale_, scale_);
    lastMouse_ = pos;
    update();
    return;
  }
  lastMouse_ = pos;
  const Vec2 p = snapped(toWorld(pos));
  const QString why = whyUnreachable(p);
  if (dragging_.kind != Handle::None && (event->buttons() & Qt::LeftButton)) {
    if (!why.isEmpty()) return refuse(why, pos);
    refusal_.clear();
    dragHandleTo(p);
    return;
  }
  if (tool_ == Tool::Select) {
    const Handle h = handleAt(pos);
    if (!(h == hover_)) {
      hover_ = h;
      setCursor(h.kind == Handle::None ? Qt::ArrowCursor : Qt::OpenHandCursor);
      update();
    }
    return;
  }
  // Drawing tools: refuse unreachable points as the cursor moves.
  refusal_.clear();
  if (tool_ == Tool::Freehand && !drawing_.empty() && (event->buttons() & Qt::LeftButton)) {
    if (!why.isEmpty()) {
      refuse(why, pos);
    } else if ((p - drawing_.back()).norm() > 0.5 / scale_ * 2) {
      const QString alongWhy = whyUnreachableAlong(along(drawing_.back(), p));
      if (alongWhy.isEmpty()) drawing_.push_back(p);
    }
  } else if (tool_ == Tool::Arc && drawing_.size() == 2) {
    // Accumulate the swept angle so that the direction and turns follow the mouse.
    const Vec2 c = drawing_[0];
    const double a0 = angleOf(drawing_[1] - c);
    double delta = std::remainder(angleOf(p - c) - (a0 + arcSweep_), 2 * kPi);
    arcSweep_ = std::clamp(arcSweep_ + delta, -2 * kPi, 2 * kPi);
  } else if (!why.isEmpty() && tool_ != Tool::Arc) {
    refuse(why, pos);
  }
  update();
}

void WorkspaceCanvas::mouseReleaseEvent(QMouseEvent* event) {
  if (panning_) {
    panning_ = false;
    setCursor(tool_ == Tool::Select ? Qt::ArrowCursor : Qt::CrossCursor);
    return;
  }
  if (event->button() != Qt::LeftButton) return;
  dragging_ = {};
  const Vec2 p = snapped(toWorld(event->position()));
  if (tool_ == Tool::Line && drawing_.size() == 1) {
    // Press–drag–release draws the line; a click without dragging waits for a second click.
    if ((p - drawing_[0]).norm() * scale_ < 3) return;
    const QString why = whyUnreachable(p);
    if (!why.isEmpty()) {
      drawing_.clear();
      return refuse(why, event->position());
    }
    const QString alongWhy = whyUnreachableAlong(along(drawing_[0], p));
    if (!alongWhy.isEmpty()) {
      drawing_.clear();
      return refuse(alongWhy, event->position());
    }
    PathSpec line;
    line.type = PathSpec::Type::Polyline;
    line.points = {drawing_[0], p};
    cancelDrawing();
    emitPath(line, tr("Draw line"), tr("Drawn line"));
  } else if (tool_ == Tool::Freehand && drawing_.size() >= 2) {
    PathSpec stroke;
    stroke.type = PathSpec::Type::Freehand;
    stroke.points = drawing_;
    stroke.smoothing = scenario_.path.type == PathSpec::Type::Freehand ? scenario_.path.smoothing
                                                                       : PathSpec{}.smoothing;
    cancelDrawing();
    emitPath(stroke, tr("Draw freehand stroke"), tr("Freehand stroke"));
  } else if (tool_ == Tool::Freehand) {
    cancelDrawing();
  }
  update();
}

void WorkspaceCanvas::mouseDoubleClickEvent(QMouseEvent* event) {
  if (tool_ == Tool::Polyline && event->button() == Qt::LeftButton) finishPolyline();
}

void WorkspaceCanvas::wheelEvent(QWheelEvent* event) {
  // Zoom about the point under the cursor.
  const QPointF pos = event->position();
  const Vec2 before = toWorld(pos);
  scale_ = std::clamp(scale_ * std::pow(1.0015, event->angleDelta().y()), kMinViewScalePxPerM,
                      kMaxViewScalePxPerM);
  const Vec2 after = toWorld(pos);
  center_ += before - after;
  autoFit_ = AutoFit::None;
  update();
}

void WorkspaceCanvas::keyPressEvent(QKeyEvent* event) {
  switch (event->key()) {
    case Qt::Key_Escape:
      cancelDrawing();
      break;
    case Qt::Key_Return:
    case Qt::Key_Enter:
      if (tool_ == Tool::Polyline) finishPolyline();
      break;
    case Qt::Key_Backspace:
      if (!drawing_.empty()) {
        drawing_.pop_back();
        update();
      }
      break;
    default:
      QWidget::keyPressEvent(event);
  }
}

void WorkspaceCanvas::leaveEvent(QEvent*) {
  cursorInside_ = false;
  hover_ = {};
  update();
}

}  // namespace trajlab
