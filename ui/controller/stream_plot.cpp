#include "controller/stream_plot.h"

#include <qcustomplot.h>
#include <QVBoxLayout>
#include <numbers>

#include "shared/palette.h"

namespace trajlab {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

}  // namespace

StreamPlot::StreamPlot(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(plot_);
  setMinimumSize(300, 140);
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot_->setAutoAddPlottableToLegend(false);

  // Two stacked rows, left margins aligned, one time axis.
  plot_->plotLayout()->clear();
  auto* margins = new QCPMarginGroup(plot_);
  QFont small = font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  auto* legend = new QCPLegend;
  legend_ = legend;
  legend->setFont(small);
  legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  legend->setWrap(4);
  legend->setMargins(QMargins(4, 1, 4, 1));
  legend->setRowSpacing(0);
  legend->setColumnSpacing(12);
  legend->setBorderPen(QPen(QColor(190, 190, 195)));
  auto* top = new QCPLayoutGrid;
  plot_->plotLayout()->addElement(0, 0, top);
  plot_->plotLayout()->setRowStretchFactor(0, 0.001);
  top->addElement(0, 0, legend);
  legend->setLayer("legend");
  for (std::size_t i = 0; i < kAxes; ++i) {
    auto* rect = new QCPAxisRect(plot_);
    rows_[i] = rect;
    plot_->plotLayout()->addElement(static_cast<int>(i) + 1, 0, rect);
    rect->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
    rect->setRangeZoomAxes(rect->axis(QCPAxis::atBottom), nullptr);  // the wheel zooms time
    rect->axis(QCPAxis::atLeft)->setLabel(tr("θ%1 [°]").arg(i + 1));
    rect->axis(QCPAxis::atLeft)->ticker()->setTickCount(3);  // legible in a short row
    rect->axis(QCPAxis::atLeft)->setTickLabelFont(small);
    rect->axis(QCPAxis::atBottom)->setTickLabelFont(small);
    rect->setMinimumMargins(QMargins(4, 2, 4, 2));
    rect->axis(QCPAxis::atBottom)->setTickLabels(i + 1 == kAxes);
    if (i + 1 == kAxes) rect->axis(QCPAxis::atBottom)->setLabel(tr("t [s]"));
    connect(rect->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this,
            [this](const QCPRange& range) {
              for (QCPAxisRect* other : rows_) other->axis(QCPAxis::atBottom)->setRange(range);
            });

    // Commanded: a line; reported: markers only.
    const QColor color = jointColor(static_cast<int>(i));
    commanded_[i] = plot_->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    commanded_[i]->setPen(QPen(color, 1.5));
    commanded_[i]->setName(tr("θ%1 commanded").arg(i + 1));
    reported_[i] = plot_->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    reported_[i]->setLineStyle(QCPGraph::lsNone);
    reported_[i]->setScatterStyle(
        QCPScatterStyle(QCPScatterStyle::ssCircle, color.darker(150), QColor(255, 255, 255), 6));
    reported_[i]->setName(tr("θ%1 reported").arg(i + 1));
    legend->addItem(new QCPPlottableLegendItem(legend, commanded_[i]));
    legend->addItem(new QCPPlottableLegendItem(legend, reported_[i]));
  }
}

void StreamPlot::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  constexpr int kLegendColumnPx = 130;  // one legend entry's width, about [px]
  const int columns = width() >= 4 * kLegendColumnPx ? 4 : 2;
  if (legend_->wrap() == columns) return;
  legend_->setWrap(columns);
  legend_->setFillOrder(legend_->fillOrder(), true);  // the entries flow again
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void StreamPlot::clear() {
  for (std::size_t i = 0; i < kAxes; ++i) {
    commanded_[i]->data()->clear();
    reported_[i]->data()->clear();
  }
  lastTick_ = -1;
  plot_->replot();
}

void StreamPlot::setCommanded(const TickStream& ticks) {
  periodUs_ = ticks.timerPeriodUs;
  pulsesPerRad_ = ticks.pulsesPerRad;
  lastTick_ = -1;
  const double period = ticks.timerPeriodUs * 1e-6;
  // The count after each period: the start plus every period's pulses so far.
  for (std::size_t i = 0; i < kAxes; ++i) {
    QVector<QCPGraphData> points;
    points.reserve(static_cast<qsizetype>(ticks.pulses.size() + 1));
    std::int64_t count = ticks.startPulses[i];
    const double degPerPulse = kDegPerRad / ticks.pulsesPerRad[i];
    points.append({0.0, count * degPerPulse});
    for (std::size_t k = 0; k < ticks.pulses.size(); ++k) {
      count += ticks.pulses[k][i];
      points.append({(k + 1) * period, count * degPerPulse});
    }
    commanded_[i]->data()->set(points, true);
    reported_[i]->data()->clear();
  }
  fit();
}

void StreamPlot::addReported(const StreamProgress& progress) {
  if (periodUs_ == 0 || progress.executedTicks == lastTick_) return;
  lastTick_ = progress.executedTicks;
  const double t = progress.executedTicks * (periodUs_ * 1e-6);
  for (std::size_t i = 0; i < kAxes; ++i)
    reported_[i]->addData(t, progress.pulses[i] * kDegPerRad / pulsesPerRad_[i]);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void StreamPlot::fit() {
  for (std::size_t i = 0; i < kAxes; ++i) {
    commanded_[i]->rescaleAxes();
    QCPAxis* y = rows_[i]->axis(QCPAxis::atLeft);
    const double margin = std::max(0.05 * y->range().size(), 0.5);
    y->setRange(y->range().lower - margin, y->range().upper + margin);
  }
  plot_->replot();
}

}  // namespace trajlab
