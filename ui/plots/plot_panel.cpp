#include "plots/plot_panel.h"

#include "shared/method_text.h"

#include <qcustomplot.h>
#include <QToolTip>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "metrics/metrics.h"
#include "plots/impulse_labels.h"
#include "project/planning.h"
#include "shared/image_export.h"
#include "shared/palette.h"

namespace trajlab {

namespace {

constexpr double kCm = 100.0;
const char* kMarksLayer = "marks";  // knot lines and block shading, under the curves
// Marks drawn at most, whatever the knot count (a file may have 100 000 knots).
constexpr int kMaxKnotLines = 200;
constexpr int kMaxBands = 100;
constexpr double kLegendColumnPx = 190;  // width of one legend column

QString jointName(int joint) {
  return joint == PlotPanel::kCartesian ? QObject::tr("Cartesian")
                                        : QObject::tr("θ%1").arg(joint + 1);
}

QString rowUnit(int row, int joint) {
  switch (row) {
    case PlotPanel::Position:
      return "°";
    case PlotPanel::Velocity:
      return "°/s";
    case PlotPanel::Acceleration:
      return "°/s²";
    default:
      return joint == PlotPanel::kCartesian ? "cm" : "°";
  }
}

// An item position in `rect`: x a time [s] on its axis, y a fraction of its height (0 at the top).
void timeAndHeight(QCPItemPosition* position, QCPAxisRect* rect) {
  position->setAxisRect(rect);
  position->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  position->setTypeX(QCPItemPosition::ptPlotCoords);
  position->setTypeY(QCPItemPosition::ptAxisRectRatio);
}

// A vertical line at time t across the whole height of `rect`.
QCPItemLine* verticalLine(QCustomPlot* plot, QCPAxisRect* rect, double t, const QPen& pen,
                          const QString& layer) {
  auto* line = new QCPItemLine(plot);
  for (QCPItemPosition* end : {line->start, line->end}) timeAndHeight(end, rect);
  line->start->setCoords(t, 0);
  line->end->setCoords(t, 1);
  line->setPen(pen);
  line->setClipAxisRect(rect);
  line->setLayer(layer);
  return line;
}

// A band from t0 to t1 across the whole height of `rect`.
void band(QCustomPlot* plot, QCPAxisRect* rect, double t0, double t1, const QBrush& brush) {
  auto* box = new QCPItemRect(plot);
  for (QCPItemPosition* corner : {box->topLeft, box->bottomRight}) timeAndHeight(corner, rect);
  box->topLeft->setCoords(t0, 0);
  box->bottomRight->setCoords(t1, 1);
  box->setPen(Qt::NoPen);
  box->setBrush(brush);
  box->setClipAxisRect(rect);
  box->setLayer(kMarksLayer);
}

}  // namespace

PlotPanel::PlotPanel(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(plot_);
  // Small enough for a workspace at the minimum window size (1024×640) beside the canvas and the
  // parameters; the legend wraps and the labels thin out at this width.
  setMinimumSize(260, 320);
  plot_->setToolTip(QString());
  plot_->setAutoAddPlottableToLegend(false);
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot_->addLayer(kMarksLayer, plot_->layer("grid"), QCustomPlot::limAbove);

  // Four stacked rows, left margins aligned, one shared time axis.
  plot_->plotLayout()->clear();
  auto* margins = new QCPMarginGroup(plot_);
  const QString labels[RowCount] = {tr("position [°]"), tr("velocity [°/s]"), tr("accel. [°/s²]"),
                                    tr("path error [°]")};
  for (int r = 0; r < RowCount; ++r) {
    auto* rect = new QCPAxisRect(plot_);
    rows_[r] = rect;
    plot_->plotLayout()->addElement(r, 0, rect);
    rect->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
    rect->setRangeDrag(Qt::Horizontal | Qt::Vertical);
    rect->setRangeZoom(Qt::Horizontal | Qt::Vertical);
    rect->setRangeZoomAxes(rect->axis(QCPAxis::atBottom), nullptr);  // wheel zooms time only
    rect->axis(QCPAxis::atLeft)->setLabel(labels[r]);
    rect->axis(QCPAxis::atBottom)->setTickLabels(r == RowCount - 1);
    rect->axis(QCPAxis::atBottom)->grid()->setSubGridVisible(false);
    for (QCPAxis* axis : rect->axes()) axis->setLayer("axes");
    connect(rect->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this,
            [this](const QCPRange& range) {
              for (QCPAxisRect* other : rows_) other->axis(QCPAxis::atBottom)->setRange(range);
            });
  }
  rows_[RowCount - 1]->axis(QCPAxis::atBottom)->setLabel(tr("t [s]"));
  QCPAxis* cartesian = rows_[PathError]->axis(QCPAxis::atRight);
  cartesian->setVisible(true);
  cartesian->setLabel(tr("Cartesian [cm]"));
  rows_[PathError]->setRangeDragAxes({rows_[PathError]->axis(QCPAxis::atBottom)},
                                     {rows_[PathError]->axis(QCPAxis::atLeft), cartesian});

  // The legend is a row of its own above the plots, so that it hides no curve and no knot label.
  legend_ = new QCPLegend;
  auto* top = new QCPLayoutGrid;
  plot_->plotLayout()->insertRow(0);
  plot_->plotLayout()->addElement(0, 0, top);
  plot_->plotLayout()->setRowStretchFactor(0, 0.001);
  top->addElement(0, 0, legend_);
  styleNote_ = new QCPTextElement(plot_, QString(), font());
  styleNote_->setTextColor(QColor(90, 90, 100));
  top->addElement(1, 0, styleNote_);  // under the legend: both fit at the narrowest width
  top->setRowSpacing(0);
  legend_->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  legend_->setWrap(4);
  legend_->setMargins(QMargins(4, 2, 4, 2));
  legend_->setLayer("legend");
  legend_->setBrush(QColor(255, 255, 255, 220));
  legend_->setBorderPen(QPen(QColor(190, 190, 195)));
  QFont small = font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  legend_->setFont(small);
  legend_->setRowSpacing(0);
  legend_->setColumnSpacing(12);

  // Mouse: drag pans, wheel zooms time, double-click resets, click sets the time, hover shows
  // values.
  connect(plot_, &QCustomPlot::mousePress, this, [this](QMouseEvent* e) { pressAt_ = e->pos(); });
  connect(plot_, &QCustomPlot::mouseRelease, this, [this](QMouseEvent* e) {
    if ((e->pos() - pressAt_).manhattanLength() > 3) {
      userZoomed_ = true;
      return;
    }
    for (QCPAxisRect* rect : rows_)
      if (rect->rect().contains(e->pos()))
        emit timeRequested(rect->axis(QCPAxis::atBottom)->pixelToCoord(e->pos().x()));
  });
  connect(plot_, &QCustomPlot::mouseWheel, this, [this] { userZoomed_ = true; });
  connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this] { resetView(); });
  connect(plot_, &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) { showValuesAt(e); });
  connect(plot_, &QCustomPlot::afterLayout, this, &PlotPanel::placeImpulseLabels);
  remark_.setSingleShot(true);
  remark_.setInterval(150);
  connect(&remark_, &QTimer::timeout, this, [this] {
    if (!plans_) return;
    plot_->clearItems();
    addMarksAndCursor();
    plot_->replot();
  });
}

QCPGraph* PlotPanel::graph(Row row, Method method, int joint) const {
  const auto it = graphs_.find({row, static_cast<int>(method), joint});
  return it == graphs_.end() ? nullptr : it->second;
}

// --- Data ---

void PlotPanel::setPlans(std::shared_ptr<const PlanSet> plans) {
  const bool sameDuration =
      plans_ && plans &&
      std::abs(plans_->main.metrics.duration - plans->main.metrics.duration) < 1e-12;
  plans_ = std::move(plans);
  plot_->clearGraphs();
  plot_->clearItems();
  legend_->clearItems();
  graphs_.clear();
  simulated_.clear();
  simulatedOverlays_.clear();
  for (QCPItemLine*& c : cursor_) c = nullptr;
  limitLines_.clear();
  rateLimitMarks_.clear();
  impulseLabels_.clear();
  impulseArrows_ = 0;
  impulseMarks_.clear();
  impulseTexts_.clear();  // deleted with the plot's items
  if (!plans_) return plot_->replot();

  const bool overlay = std::any_of(plans_->overlays.begin(), plans_->overlays.end(),
                                   [](const MethodOutcome& o) { return o.result.has_value(); });
  overlayNote_ = overlay ? tr("— θ1   - - θ2   ··· Cartesian") : QString();
  for (const MethodOutcome& o : plans_->overlays)
    if (o.result) addMethod(*o.result, *plans_, true);
  addMethod(plans_->main, *plans_, overlay);
  addMarksAndCursor();
  fitRows(sameDuration && userZoomed_);
  plot_->replot();
}

// The curves of one method. Colours: by joint for a single method, by method when overlaid
// (then θ1 solid, θ2 dashed, Cartesian dotted).
void PlotPanel::addMethod(const PlanResult& result, const PlanSet& plans, bool overlay) {
  const auto& samples = result.samples;
  const int n = static_cast<int>(samples.size());
  QVector<double> t(n);
  QVector<double> values[RowCount][3];
  for (auto& row : values)
    for (auto& v : row) v.resize(n);
  for (int i = 0; i < n; ++i) {
    const Sample& s = samples[i];
    t[i] = s.t;
    // Joint error against the desired joints IK(p_d(t)), which the core computes once per scenario
    // on the same servo grid as every method's samples (the metrics' definition).
    const Joints& desiredQ = plans.prepared.reference.q[i];
    for (int j = 0; j < 2; ++j) {
      values[Position][j][i] = radToDeg(s.q[j]);
      values[Velocity][j][i] = radToDeg(s.dq[j]);
      values[Acceleration][j][i] = radToDeg(s.ddq[j]);
      values[PathError][j][i] = radToDeg(std::abs(s.q[j] - desiredQ[j]));
    }
    values[PathError][kCartesian][i] = (s.tool - s.desired).norm() * kCm;
  }
  const Method m = result.settings.method;
  const bool main = m == plans.main.settings.method;
  for (int r = 0; r < RowCount; ++r) {
    for (int j = 0; j < (r == PathError ? 3 : 2); ++j) {
      QCPAxis* valueAxis = rows_[r]->axis(j == kCartesian ? QCPAxis::atRight : QCPAxis::atLeft);
      QCPGraph* g = plot_->addGraph(rows_[r]->axis(QCPAxis::atBottom), valueAxis);
      g->setData(t, values[r][j], true);
      QPen pen(overlay ? methodColor(m) : (j == kCartesian ? QColor(60, 60, 60) : jointColor(j)));
      pen.setWidthF((overlay && main ? 2.2 : 1.4) * presentationScale_);
      pen.setStyle(j == 0 ? Qt::SolidLine
                          : (j == 1 ? (overlay ? Qt::DashLine : Qt::SolidLine) : Qt::DotLine));
      g->setPen(pen);
      graphs_[{r, static_cast<int>(m), j}] = g;
      // Legend: joints for one method; methods when overlaid.
      if (r == Position && !overlay) {
        g->setName(jointName(j));
        g->addToLegend(legend_);
      } else if (r == Position && overlay && j == 0) {
        g->setName(methodName(m) + (main ? tr(" (current)") : QString()));
        g->addToLegend(legend_);
      } else if (r == PathError && j == kCartesian && !overlay) {
        g->setName(tr("Cartesian (right axis)"));
        g->addToLegend(legend_);
      }
    }
  }
}

void PlotPanel::setSimulation(std::shared_ptr<const ShownSimulation> simulation) {
  for (const auto& [key, g] : simulated_) plot_->removeGraph(g);
  for (QCPGraph* g : simulatedOverlays_) plot_->removeGraph(g);
  simulated_.clear();
  simulatedOverlays_.clear();
  showNote();
  if (!simulation || !plans_ || simulation->plans != plans_ || !simulation->main)
    return plot_->replot();
  // The current method's actual θ, θ̇ and tracking error; each overlaid method's tracking error
  // beside it, in its colour, so that the methods' tracking can be compared.
  const bool overlay = !plans_->overlays.empty();
  addSimulated(*simulation->main, plans_->main, true, overlay);
  for (size_t i = 0; i < simulation->overlays.size() && i < plans_->overlays.size(); ++i)
    if (simulation->overlays[i] && plans_->overlays[i].result)
      addSimulated(*simulation->overlays[i], *plans_->overlays[i].result, false, overlay);
  showNote();
  fitRows(true);
  plot_->replot();
}

void PlotPanel::addSimulated(const SimulationResult& simulation, const PlanResult& plan,
                             bool current, bool overlay) {
  const auto& tracked = simulation.samples;
  const auto& planned = plan.samples;
  if (tracked.size() != planned.size()) return;  // one per planned sample
  const int n = static_cast<int>(tracked.size());
  QVector<double> t(n);
  QVector<double> values[RowCount][2];
  for (int r : {Position, Velocity, PathError})
    for (auto& v : values[r]) v.resize(n);
  for (int i = 0; i < n; ++i) {
    t[i] = tracked[i].t;
    for (int j = 0; j < 2; ++j) {
      values[Position][j][i] = radToDeg(tracked[i].q[j]);
      values[Velocity][j][i] = radToDeg(tracked[i].dq[j]);
      values[PathError][j][i] = radToDeg(std::abs(tracked[i].q[j] - planned[i].q[j]));
    }
  }
  // Thin and lighter than the planned curves, dash-dot-dotted (the accelerations are left out:
  // the servo's are spiky at every set-point step and would squeeze the planned ones). Overlaid
  // methods show their tracking error only.
  const std::vector<int> rows =
      current ? std::vector<int>{Position, Velocity, PathError} : std::vector<int>{PathError};
  for (int r : rows)
    for (int j = 0; j < 2; ++j) {
      QCPGraph* g =
          plot_->addGraph(rows_[r]->axis(QCPAxis::atBottom), rows_[r]->axis(QCPAxis::atLeft));
      g->setData(t, values[r][j], true);
      QPen pen((overlay ? methodColor(plan.settings.method) : jointColor(j)).lighter(140));
      pen.setWidthF(1.2 * presentationScale_);
      pen.setStyle(Qt::DashDotDotLine);
      g->setPen(pen);
      if (current)
        simulated_[{r, j}] = g;
      else
        simulatedOverlays_.push_back(g);
    }
}

void PlotPanel::showNote() {
  styleNote_->setText(
      simulated_.empty()
          ? plansNote_
          : plansNote_ + "\n" +
                tr("simulated (lighter, dash-dot-dot): θ, θ̇; error row: |actual − planned|, of "
                   "every method shown"));
}

QCPGraph* PlotPanel::simulatedGraph(Row row, int joint) const {
  const auto it = simulated_.find({row, joint});
  return it == simulated_.end() ? nullptr : it->second;
}

void PlotPanel::addMarksAndCursor() {
  addMarks(*plans_);
  for (int r = 0; r < RowCount; ++r)
    cursor_[r] = verticalLine(plot_, rows_[r], time_, QPen(QColor(210, 0, 40), 1.5), "overlay");
}

// Knot lines (labelled P_k on top), shading of every other planning block, δ arrows for impulses.
void PlotPanel::addMarks(const PlanSet& plans) {
  const PlanResult& main = plans.main;
  const auto& pieces = main.trajectory.pieces();
  std::map<int, std::pair<double, double>> blocks;
  for (const auto& piece : pieces) {
    auto [it, fresh] = blocks.try_emplace(piece.block, piece.t0, piece.t0 + piece.duration);
    it->second.first = std::min(it->second.first, piece.t0);
    it->second.second = std::max(it->second.second, piece.t0 + piece.duration);
  }
  if (blocks.size() <= 2 * kMaxBands)
    for (const auto& [block, span] : blocks)
      if (block % 2 == 1)
        for (QCPAxisRect* rect : rows_)
          band(plot_, rect, span.first, span.second, QColor(0, 0, 0, 14));

  const auto& knotTimes = plans.prepared.knots.time;
  const int n = static_cast<int>(knotTimes.size()) - 1;
  const int lineEvery = std::max(1, (n + kMaxKnotLines - 1) / kMaxKnotLines);
  // Knot labels no closer than a label's width on screen (the row's width is about the panel's).
  const double t0 = knotTimes.front(), t1 = knotTimes.back();
  const double labelPx = QFontMetrics(font()).horizontalAdvance(QString("P%1").arg(n)) + 6;
  const double labelGap = (t1 - t0) * labelPx / std::max(100, plot_->width() - 90);
  double lastLabel = -std::numeric_limits<double>::infinity();
  QFont small = font();
  small.setPointSizeF(small.pointSizeF() * 0.8);
  for (int k = 0; k <= n; ++k) {
    if (k % lineEvery == 0 || k == n)
      for (QCPAxisRect* rect : rows_)
        verticalLine(plot_, rect, knotTimes[k], QPen(QColor(120, 120, 130), 0, Qt::DotLine),
                     kMarksLayer);
    if (knotTimes[k] - lastLabel < labelGap) continue;
    lastLabel = knotTimes[k];
    auto* label = new QCPItemText(plot_);
    label->position->setAxisRect(rows_[Position]);
    label->position->setAxes(rows_[Position]->axis(QCPAxis::atBottom),
                             rows_[Position]->axis(QCPAxis::atLeft));
    label->position->setTypeX(QCPItemPosition::ptPlotCoords);
    label->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
    label->position->setCoords(knotTimes[k], 0);
    label->setPositionAlignment(Qt::AlignTop | Qt::AlignHCenter);
    label->setText(QString("P%1").arg(k));
    label->setFont(small);
    label->setColor(QColor(90, 90, 100));
    label->setClipToAxisRect(false);
    label->setLayer(kMarksLayer);
  }

  addLimits(plans, small);
  addRateLimits(plans, small);
  addImpulses(plans, small);
  addContinuity(plans, small);
}

// Just under the acceleration row, at each knot the current method passes below C2: "C1" where the
// acceleration jumps, "C0" where the velocity jumps (an impulse), coloured so that the eye finds
// them; no closer than a label's width, the weaker knot kept when two would crowd.
void PlotPanel::addContinuity(const PlanSet& plans, const QFont& small) {
  continuityMarks_.clear();
  const auto& continuity = plans.main.metrics.continuity;
  const auto& knotTimes = plans.prepared.knots.time;
  if (continuity.size() != knotTimes.size() || knotTimes.size() < 2) return;
  const double t0 = knotTimes.front(), t1 = knotTimes.back();
  const double labelPx = QFontMetrics(small).horizontalAdvance("C0") + 6;
  const double gap = (t1 - t0) * labelPx / std::max(100, plot_->width() - 90);
  QCPAxisRect* acc = rows_[Acceleration];
  std::optional<std::size_t> last;  // the last knot marked
  for (std::size_t k = 0; k < knotTimes.size(); ++k) {
    if (continuity[k] == Continuity::C2) continue;
    if (last && knotTimes[k] - knotTimes[*last] < gap) {
      if (continuity[k] >= continuity[*last]) continue;  // keep the weaker of the two
      continuityMarks_.pop_back();
    }
    last = k;
    continuityMarks_.push_back({static_cast<int>(k), continuityName(continuity[k])});
  }
  for (const auto& [k, name] : continuityMarks_) {
    auto* label = new QCPItemText(plot_);
    label->position->setAxisRect(acc);
    label->position->setAxes(acc->axis(QCPAxis::atBottom), acc->axis(QCPAxis::atLeft));
    label->position->setTypeX(QCPItemPosition::ptPlotCoords);
    label->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
    label->position->setCoords(knotTimes[k], 1);  // just below the row, clear of the δ labels
    label->setPositionAlignment(Qt::AlignTop | Qt::AlignHCenter);
    label->setText(name);
    label->setFont(small);
    label->setColor(name == "C0" ? QColor(190, 30, 30) : QColor(200, 120, 0));
    label->setClipToAxisRect(false);
    label->setLayer(kMarksLayer);
  }
  if (!continuityMarks_.empty()) {
    plansNote_ += "\n" + tr("under θ̈: C1 where the acceleration jumps, C0 where the velocity "
                            "jumps (δ) at a knot");
    showNote();
  }
}

// The joint limits in the position row: a dashed line per limit, and the limits in words (the
// lines are off screen when the motion stays far from them).
void PlotPanel::addLimits(const PlanSet& plans, const QFont& small) {
  QCPAxisRect* pos = rows_[Position];
  limitLines_.clear();
  const auto& limits = plans.prepared.scenario.robot.jointLimitsDeg;
  for (int j = 0; j < 2; ++j) {
    for (double deg : limits[j]) {
      auto* line = new QCPItemStraightLine(plot_);
      line->point1->setAxes(pos->axis(QCPAxis::atBottom), pos->axis(QCPAxis::atLeft));
      line->point2->setAxes(pos->axis(QCPAxis::atBottom), pos->axis(QCPAxis::atLeft));
      line->point1->setCoords(0, deg);
      line->point2->setCoords(1, deg);
      line->setClipAxisRect(pos);
      line->setPen(QPen(jointColor(j), 1.2, Qt::DashDotLine));
      line->setLayer(kMarksLayer);
      limitLines_.push_back({j, deg});
    }
  }
  // Beside the legend, not in the row, where it would cover the knot labels.
  const QString words = tr("joint limits (dash-dot): θ1 [%1°, %2°] · θ2 [%3°, %4°]")
                            .arg(limits[0][0])
                            .arg(limits[0][1])
                            .arg(limits[1][0])
                            .arg(limits[1][1]);
  plansNote_ = overlayNote_.isEmpty() ? words : overlayNote_ + "\n" + words;
  showNote();
  styleNote_->setFont(small);
}

// The rate limits (robot.limits) of the current method in the velocity and acceleration rows: ±
// the limit as dashed lines in the joint's colour, and a solid line where the motion first
// exceeds it (core's LimitCheck); the jerk, which has no row, in the note.
void PlotPanel::addRateLimits(const PlanSet& plans, const QFont& small) {
  QStringList jerk;
  for (const LimitCheck& check : plans.main.metrics.limitChecks) {
    const int j = check.joint;
    const double limitDeg = radToDeg(check.limit);
    if (check.kind == RateKind::Jerk) {
      if (check.exceeded())
        jerk << tr("θ%1 jerk above %2 °/s³ first at %3 s")
                    .arg(j + 1)
                    .arg(limitDeg)
                    .arg(*check.firstExceeded, 0, 'f', 4);
      continue;
    }
    const Row row = check.kind == RateKind::Velocity ? Velocity : Acceleration;
    QCPAxisRect* rect = rows_[row];
    for (double y : {limitDeg, -limitDeg}) {
      auto* line = new QCPItemStraightLine(plot_);
      line->point1->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
      line->point2->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
      line->point1->setCoords(0, y);
      line->point2->setCoords(1, y);
      line->setClipAxisRect(rect);
      line->setPen(QPen(jointColor(j), 1.2, Qt::DashLine));
      line->setLayer(kMarksLayer);
    }
    if (!check.exceeded()) continue;
    const double t = *check.firstExceeded;
    verticalLine(plot_, rect, t, QPen(jointColor(j), 2), kMarksLayer);
    auto* label = new QCPItemText(plot_);
    timeAndHeight(label->position, rect);
    label->position->setCoords(t, 0.02);
    // Right of the line in the first half of the motion, left of it in the second.
    const auto& knots = plans.prepared.knots.time;
    const bool late = t > 0.5 * (knots.front() + knots.back());
    label->setPositionAlignment(Qt::AlignTop | (late ? Qt::AlignRight : Qt::AlignLeft));
    label->setText(tr(" θ%1 > %2 ").arg(j + 1).arg(check.impulse ? tr("limit (δ)") : tr("limit")));
    label->setFont(small);
    label->setColor(jointColor(j));
    label->setClipToAxisRect(true);
    label->setClipAxisRect(rect);
    label->setLayer(kMarksLayer);
    rateLimitMarks_.push_back({row, j, t});
  }
  if (plans.main.metrics.limitChecks.empty()) return;
  plansNote_ += " · " + tr("rate limits dashed, solid where first exceeded");
  if (!jerk.isEmpty()) plansNote_ += " · " + jerk.join(" · ");
  showNote();
}

// Velocity jumps as arrows in the acceleration row, for the current method and the overlaid ones
// (one scale for all: the largest reaches ~90 % of the finite acceleration's extent, or a fixed
// height when the finite part is zero, as for Linear). The current method's largest jumps are
// labelled, as many as fit without overlapping each other or the axes.
void PlotPanel::addImpulses(const PlanSet& plans, const QFont& small) {
  std::vector<const PlanResult*> shown{&plans.main};
  for (const MethodOutcome& o : plans.overlays)
    if (o.result) shown.push_back(&*o.result);
  const bool overlay = shown.size() > 1;
  double maxAcc = 0, maxJump = 0;
  for (const PlanResult* r : shown) {
    for (const Sample& s : r->samples)
      maxAcc = std::max({maxAcc, std::abs(s.ddq[0]), std::abs(s.ddq[1])});
    for (const auto& jm : r->metrics.joints)
      for (const Impulse& imp : jm.impulses) maxJump = std::max(maxJump, std::abs(imp.dv));
  }
  impulseExtent_ = 0;
  impulseArrows_ = 0;
  impulseMarks_.clear();
  impulseTexts_.clear();  // deleted with the plot's items
  if (maxJump <= 0) return;
  const double height = maxAcc > 1e-9 ? 0.9 * radToDeg(maxAcc) : 100.0;
  const double perJump = height / radToDeg(maxJump);
  QCPAxisRect* acc = rows_[Acceleration];
  for (const PlanResult* r : shown) {
    const bool main = r == &plans.main;
    for (int j = 0; j < 2; ++j) {
      for (const Impulse& imp : r->metrics.joints[j].impulses) {
        const double tip = radToDeg(imp.dv) * perJump;
        auto* arrow = new QCPItemLine(plot_);
        arrow->setClipAxisRect(acc);
        for (QCPItemPosition* end : {arrow->start, arrow->end}) {
          end->setAxisRect(acc);
          end->setAxes(acc->axis(QCPAxis::atBottom), acc->axis(QCPAxis::atLeft));
        }
        arrow->start->setCoords(imp.t, 0);
        arrow->end->setCoords(imp.t, tip);
        arrow->setHead(QCPLineEnding(QCPLineEnding::esSpikeArrow, main ? 7 : 5, main ? 9 : 7));
        QPen pen(overlay ? methodColor(r->settings.method) : jointColor(j), main ? 1.6 : 1.1);
        if (overlay && j == 1) pen.setStyle(Qt::DashLine);
        arrow->setPen(pen);
        ++impulseArrows_;
        impulseExtent_ = std::max(impulseExtent_, std::abs(tip));
      }
    }
  }
  // The current method's jumps, labelled once the layout is known (placeImpulseLabels).
  for (int j = 0; j < 2; ++j)
    for (const Impulse& imp : plans.main.metrics.joints[j].impulses)
      impulseMarks_.push_back({imp.t, j, radToDeg(imp.dv)});
  impulseFont_ = small;
}

// After every layout (a new plan, a resize, a zoom or pan): the δ labels laid out in pixels in the
// band at the top of the acceleration row (plots/impulse_labels.h), as texts in the joints'
// colours on a light box, so that an arrow passing under one does not hide it.
void PlotPanel::placeImpulseLabels() {
  for (QCPItemText* text : impulseTexts_) plot_->removeItem(text);
  impulseTexts_.clear();
  impulseLabels_.clear();
  if (impulseMarks_.empty()) return;
  QCPAxisRect* acc = rows_[Acceleration];
  QCPAxis* time = acc->axis(QCPAxis::atBottom);
  const QRect area = acc->rect();
  ImpulseLabelBand band{[time](double t) { return time->coordToPixel(t); },
                        area.left() + 2.0,
                        area.right() - 2.0,
                        area.top() + 2,
                        6,
                        QMargins(3, 0, 3, 0),
                        QStringLiteral("°/s")};
  for (const ImpulseLabel& label :
       layOutImpulseLabels(impulseMarks_, band, QFontMetrics(impulseFont_))) {
    auto* text = new QCPItemText(plot_);
    text->setClipAxisRect(acc);
    text->position->setType(QCPItemPosition::ptAbsolute);
    text->position->setCoords(label.box.left() + 0.5 * label.box.width(), label.box.top());
    text->setPositionAlignment(Qt::AlignTop | Qt::AlignHCenter);
    text->setPadding(band.padding);
    text->setText(label.text);
    text->setFont(impulseFont_);
    text->setColor(jointColor(label.joint));
    text->setBrush(QColor(255, 255, 255, 200));
    impulseTexts_.push_back(text);
    impulseLabels_.push_back(label.text);
  }
}

// --- View ---

void PlotPanel::fitRows(bool keepTime) {
  if (!plans_) return;
  if (!keepTime) {
    const double t0 = plans_->main.samples.front().t, t1 = plans_->main.samples.back().t;
    const double pad = 0.02 * (t1 - t0);
    rows_[0]->axis(QCPAxis::atBottom)->setRange(t0 - pad, t1 + pad);  // the others follow
  }
  for (int r = 0; r < RowCount; ++r) {
    for (QCPAxis::AxisType side : {QCPAxis::atLeft, QCPAxis::atRight}) {
      QCPAxis* axis = rows_[r]->axis(side);
      if (axis->graphs().isEmpty()) continue;
      axis->rescale(true);
      QCPRange range = axis->range();
      // Room above the δ arrows for their labels (two lines), and some below.
      if (r == Acceleration) range.expand(QCPRange(-1.3 * impulseExtent_, 2.2 * impulseExtent_));
      if (r == PathError) range.lower = 0;
      if (range.size() < 1e-9) range = QCPRange(range.center() - 1, range.center() + 1);
      const double pad = 0.08 * range.size();
      axis->setRange(r == PathError ? range.lower : range.lower - pad, range.upper + pad);
    }
  }
}

void PlotPanel::setPresentationScale(double scale) {
  // Rescale what is drawn now (lines, the axes' fonts) from the old scale to the new.
  const double k = scale / presentationScale_;
  presentationScale_ = scale;
  for (int i = 0; i < plot_->graphCount(); ++i) {
    QPen pen = plot_->graph(i)->pen();
    pen.setWidthF(pen.widthF() * k);
    plot_->graph(i)->setPen(pen);
  }
  const auto scaled = [k](QFont f) {
    f.setPointSizeF(f.pointSizeF() * k);
    return f;
  };
  for (QCPAxisRect* rect : rows_)
    for (QCPAxis* axis : rect->axes()) {
      axis->setTickLabelFont(scaled(axis->tickLabelFont()));
      axis->setLabelFont(scaled(axis->labelFont()));
    }
  legend_->setFont(scaled(legend_->font()));
  plot_->replot();
}

void PlotPanel::resetView() {
  userZoomed_ = false;
  fitRows(false);
  plot_->replot();
}

void PlotPanel::setTime(double t) {
  time_ = t;
  for (QCPItemLine* c : cursor_) {
    if (!c) return;
    c->start->setCoords(t, 0);
    c->end->setCoords(t, 1);
  }
  plot_->layer("overlay")->replot();
}

void PlotPanel::showValuesAt(QMouseEvent* event) {
  if (event->buttons() != Qt::NoButton) return;
  for (int r = 0; r < RowCount; ++r) {
    if (!rows_[r]->rect().contains(event->pos())) continue;
    const double t = rows_[r]->axis(QCPAxis::atBottom)->pixelToCoord(event->pos().x());
    QString text = tr("t = %1 s").arg(t, 0, 'f', 3);
    for (const auto& [key, g] : graphs_) {
      const auto [row, method, joint] = key;
      if (row != r || g->data()->isEmpty()) continue;
      auto it = g->data()->findBegin(t);
      if (it == g->data()->constEnd()) continue;
      text += QString("\n%1 %2: %3 %4")
                  .arg(methodName(static_cast<Method>(method)), jointName(joint))
                  .arg(it->value, 0, 'f', 3)
                  .arg(rowUnit(r, joint));
    }
    QToolTip::showText(event->globalPosition().toPoint(), text, plot_);
    return;
  }
  QToolTip::hideText();
}

void PlotPanel::resizeEvent(QResizeEvent* event) {
  // As many legend columns as fit, so that no entry is cut at narrow widths.
  legend_->setWrap(std::max(1, static_cast<int>(width() / kLegendColumnPx)));
  QWidget::resizeEvent(event);
  remark_.start();  // the knot labels' spacing depends on the width
}

void PlotPanel::exportTo(const QString& file) const {
  exportPlot(file, *plot_, plot_->size());
}

}  // namespace trajlab
