#include "lookahead/lookahead_strip.h"

#include <QPainter>
#include <algorithm>

#include "plan/planner_settings.h"
#include "project/planning.h"
#include "shared/display_units.h"
#include "shared/method_text.h"
#include "shared/palette.h"

namespace trajlab {

namespace {

constexpr int kMargin = 14;       // left and right [px]
constexpr int kTrackHeight = 48;  // below the caption: blocks, pieces, knots and their labels [px]
constexpr int kCaptionFlags = Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap;
constexpr double kKnotRadius = 4.5;
constexpr double kMinKnotSpacing = 7;  // closer knots are drawn as a bar [px]

const QColor kReceived(40, 40, 40);
const QColor kPending(190, 190, 190);
const QColor kExecuting(230, 140, 0);
const QColor kWindow(60, 120, 220);

QString knotRange(int first, int last) {
  if (first == last) return QString("P%1").arg(first);
  return QString("P%1…P%2").arg(first).arg(last);
}

}  // namespace

LookaheadStrip::LookaheadStrip(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  setToolTip(
      tr("The on-line planner at the time cursor: the knots it has received (solid; the others "
         "are still to come, dim), the knots the piece under execution was planned from (dashed "
         "box) and those the planner keeps (solid box), the piece under execution (orange), the "
         "pieces already planned and fixed (solid) and those not yet planned (dashed); shaded "
         "bands are planning blocks"));
  problem_ = tr("no plan yet");
  updateHeight();
}

QSize LookaheadStrip::sizeHint() const {
  return {800, height()};
}

QSize LookaheadStrip::minimumSizeHint() const {
  return {300, height()};
}

void LookaheadStrip::resizeEvent(QResizeEvent*) {
  updateHeight();
}

void LookaheadStrip::updateHeight() {
  // The caption wraps to the width; its longest forms (at the start and at the end of the motion)
  // set the height, so that it does not jump while playing.
  const QRect box(0, 0, std::max(1, width() - 2 * kMargin), 10000);
  int lines = fontMetrics().boundingRect(box, kCaptionFlags, caption()).height();
  if (timeline_) {
    for (const double t : {knotTimes_.front(), knotTimes_.back()})
      lines = std::max(
          lines,
          fontMetrics().boundingRect(box, kCaptionFlags, captionFor(timeline_->at(t))).height());
  }
  captionHeight_ = lines + 4;
  setFixedHeight(captionHeight_ + kTrackHeight);
}

void LookaheadStrip::setPlans(const std::shared_ptr<const PlanSet>& plans) {
  timeline_.reset();
  knotTimes_.clear();
  problem_.clear();
  if (!plans) {
    problem_ = tr("no plan yet");
  } else {
    method_ = QString::fromStdString(methodLabel(plans->main.settings));
    color_ = methodColor(plans->main.settings.method);
    try {
      timeline_.emplace(plans->main.settings, plans->prepared.jointKnots);
      knotTimes_ = plans->prepared.knots.time;
    } catch (const std::exception& e) {
      problem_ = tr("the on-line planner cannot run: %1").arg(inDisplayUnits(e.what()));
    }
  }
  updateHeight();
  update();
}

void LookaheadStrip::setTime(double t) {
  if (t == time_) return;
  time_ = t;
  update();
}

std::optional<LookaheadState> LookaheadStrip::state() const {
  if (!timeline_) return std::nullopt;
  return timeline_->at(time_);
}

QString LookaheadStrip::caption() const {
  const std::optional<LookaheadState> s = state();
  return s ? captionFor(*s) : tr("Look-ahead: %1").arg(problem_);
}

QString LookaheadStrip::captionFor(const LookaheadState& state) const {
  const LookaheadState* s = &state;
  const int n = timeline_->knotCount() - 1;
  const int pieces = static_cast<int>(timeline_->pieces().size());
  return tr("%1 on-line: received %2 of P0…P%3 · executing piece %4 of %5 (block %6, P%7P%8), "
            "planned from %9 · %10 planned · holds %11 knot%12 (%13), %14 coefficients, %15 bytes")
      .arg(method_)
      .arg(knotRange(0, s->knotsReceived - 1))
      .arg(n)
      .arg(s->piece + 1)
      .arg(pieces)
      .arg(s->block + 1)
      .arg(s->segment)
      .arg(s->segment + 1)
      .arg(knotRange(s->windowFirstKnot, s->knotsReceived - 1))
      .arg(s->piecesFixed)
      .arg(s->heldKnots)
      .arg(s->heldKnots == 1 ? "" : "s")
      .arg(knotRange(s->heldFirstKnot, s->knotsReceived - 1))
      .arg(s->keptCoefficients)
      .arg(s->bytes);
}

void LookaheadStrip::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().window());
  p.setPen(palette().color(QPalette::WindowText));
  p.drawText(QRectF(kMargin, 2, width() - 2 * kMargin, captionHeight_), kCaptionFlags, caption());
  const std::optional<LookaheadState> s = state();
  if (!s || knotTimes_.size() < 2) return;

  const double t0 = knotTimes_.front(), t1 = knotTimes_.back();
  const double left = kMargin, right = width() - kMargin;
  const auto x = [&](double t) { return left + (t - t0) / (t1 - t0) * (right - left); };
  const double track = captionHeight_ + 18;  // the pieces' line [px]
  const double bandTop = track - 12, bandHeight = 24;
  const std::vector<TimelinePiece>& pieces = timeline_->pieces();

  // Planning blocks as alternating bands, where they are wide enough to tell apart.
  if (right - left >= 3.0 * (pieces.back().block + 1)) {
    for (size_t i = 0; i < pieces.size();) {
      size_t j = i;
      while (j < pieces.size() && pieces[j].block == pieces[i].block) ++j;
      const double a = x(pieces[i].t0), b = x(pieces[j - 1].t0 + pieces[j - 1].duration);
      p.fillRect(QRectF(a, bandTop, b - a, bandHeight),
                 pieces[i].block % 2 ? QColor(232, 236, 244) : QColor(244, 246, 250));
      i = j;
    }
  }

  // The planner's window: the knots the executing piece was planned from (dashed), and those it
  // keeps (solid).
  const double last = x(knotTimes_[s->knotsReceived - 1]);
  const auto box = [&](int first, double halfHeight, Qt::PenStyle style, int alpha) {
    const double a = x(knotTimes_[first]);
    QColor fill = kWindow;
    fill.setAlpha(alpha);
    p.setPen(QPen(kWindow, 1.2, style));
    p.setBrush(fill);
    p.drawRoundedRect(QRectF(a - 9, track - halfHeight, last - a + 18, 2 * halfHeight), 6, 6);
  };
  box(s->windowFirstKnot, 11, Qt::DashLine, 20);
  box(s->heldFirstKnot, 8, Qt::SolidLine, 50);
  p.setBrush(Qt::NoBrush);

  // Pieces: fixed ones solid in the method's colour, the executing one orange, the rest dashed.
  const auto line = [&](int from, int to, const QPen& pen) {  // pieces [from, to)
    if (from >= to) return;
    p.setPen(pen);
    p.drawLine(QPointF(x(pieces[from].t0), track),
               QPointF(x(pieces[to - 1].t0 + pieces[to - 1].duration), track));
  };
  line(0, s->piece, QPen(color_.lighter(140), 3));      // executed
  line(s->piece + 1, s->piecesFixed, QPen(color_, 3));  // planned, kept
  line(s->piecesFixed, static_cast<int>(pieces.size()), QPen(kPending, 2, Qt::DashLine));
  line(s->piece, s->piece + 1, QPen(kExecuting, 6, Qt::SolidLine, Qt::RoundCap));

  // Knots: received solid, the rest dim; labelled where there is room.
  const int knots = static_cast<int>(knotTimes_.size());
  const double spacing = (right - left) / (knots - 1);
  QFont small = font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  p.setFont(small);
  if (spacing >= kMinKnotSpacing) {
    double labelEnd = -1e9;  // right edge of the last label drawn [px]
    for (int k = 0; k < knots; ++k) {
      const bool received = k < s->knotsReceived;
      const QPointF c(x(knotTimes_[k]), track);
      p.setPen(QPen(received ? kReceived : kPending, 1.5));
      p.setBrush(received ? QBrush(kReceived) : QBrush(Qt::white));
      p.drawEllipse(c, kKnotRadius, kKnotRadius);
      const QString label = QString("P%1").arg(k);
      const double half = 0.5 * p.fontMetrics().horizontalAdvance(label) + 2;
      if (c.x() - half >= labelEnd) {
        p.setPen(received ? kReceived : kPending);
        p.drawText(QRectF(c.x() - half, track + 9, 2 * half, 14), Qt::AlignCenter, label);
        labelEnd = c.x() + half;
      }
    }
  } else {
    p.setPen(QPen(kReceived, 8));
    p.drawLine(QPointF(left, track), QPointF(x(knotTimes_[s->knotsReceived - 1]), track));
  }
  p.setBrush(Qt::NoBrush);

  // The time cursor.
  const double cx = x(std::clamp(time_, t0, t1));
  p.setPen(QPen(QColor(200, 30, 30), 1.5));
  p.drawLine(QPointF(cx, bandTop - 2), QPointF(cx, bandTop + bandHeight + 2));
}

}  // namespace trajlab
