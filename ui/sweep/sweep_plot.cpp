#include "sweep/sweep_plot.h"

#include <qcustomplot.h>

#include <QLabel>
#include <QScrollArea>
#include <QVBoxLayout>
#include <limits>

#include "shared/display_units.h"
#include "shared/image_export.h"
#include "shared/method_text.h"
#include "shared/palette.h"
#include "tune/metric_path.h"
#include "tune/swept_key.h"

namespace trajlab {

namespace {

// At most this many errors are listed (a sweep may hold 1001 values per method).
constexpr int kMaxListedErrors = 50;

}  // namespace

SweepPlot::SweepPlot(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  plot_->setMinimumHeight(220);
  plot_->legend->setFont(font());
  plot_->legend->setFillOrder(QCPLegend::foColumnsFirst);
  plot_->legend->setWrap(3);
  plot_->legend->setBorderPen(Qt::NoPen);
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  errorList_ = new QLabel(this);
  errorList_->setWordWrap(true);
  errorList_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  errorList_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  errorList_->setStyleSheet("color: #b00020;");
  errorScroll_ = new QScrollArea(this);
  errorScroll_->setWidget(errorList_);
  errorScroll_->setWidgetResizable(true);
  errorScroll_->setFrameShape(QFrame::NoFrame);
  errorScroll_->setMaximumHeight(6 * fontMetrics().lineSpacing());
  layout->addWidget(plot_, 1);
  layout->addWidget(errorScroll_);
  clear();
}

void SweepPlot::showLegend(bool shown) {
  // The legend in a row of its own under the axes, so that it never hides a line; out of the
  // layout while empty (an empty legend in QCustomPlot's grid squeezes the axes to its width).
  QCPLayoutGrid* layout = plot_->plotLayout();
  const bool placed = layout->hasElement(1, 0);
  if (shown && !placed) {
    layout->addElement(1, 0, plot_->legend);
    layout->setRowStretchFactor(1, 0.001);
  } else if (!shown && placed) {
    layout->take(plot_->legend);
    layout->simplify();
  }
  plot_->legend->setVisible(shown);
}

void SweepPlot::clear() {
  plot_->clearGraphs();
  key_.clear();
  metric_.clear();
  showLegend(false);
  errors_.clear();
  errorList_->setText(tr("No errors."));
  errorScroll_->hide();
  drawMarks();  // none without a sweep; replots
}

void SweepPlot::setResult(const SweepResult& result, const std::string& metric) {
  clear();
  key_ = result.key;
  metric_ = metric;
  const QString key = QString::fromStdString(result.key);
  plot_->xAxis->setLabel(key);
  plot_->yAxis->setLabel(QString::fromStdString(metric));
  int listed = 0;
  const double gap = std::numeric_limits<double>::quiet_NaN();
  for (const SweptMethod& m : result.methods) {
    QCPGraph* graph = plot_->addGraph();
    graph->setName(methodName(m.method));
    const QColor colour = methodColor(m.method);
    graph->setPen(QPen(colour, 2));
    graph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, colour, colour, 5));
    QVector<double> x, y;
    for (size_t i = 0; i < m.rows.size() && i < result.values.size(); ++i) {
      const double value = result.values[i];
      x.push_back(value);
      const auto& row = m.rows[i];
      QString why;
      if (row.contains("error")) {
        why = inDisplayUnits(row["error"].get<std::string>());
      } else {
        try {
          y.push_back(metricValue(row, metric));
          continue;
        } catch (const std::exception& e) {
          why = inDisplayUnits(e.what());
        }
      }
      y.push_back(gap);  // QCustomPlot draws NaN as a gap in the line
      ++listed;
      if (errors_.size() < kMaxListedErrors)
        errors_ << tr("%1 at %2 = %3: %4")
                       .arg(methodName(m.method), key,
                            QString::fromStdString(keyValueText(value, result.integer)), why);
    }
    graph->setData(x, y, true);
  }
  if (listed > errors_.size()) errors_ << tr("… and %1 more").arg(listed - errors_.size());
  if (!errors_.isEmpty()) {
    errorList_->setText(tr("Could not run:\n") + errors_.join('\n'));
    errorScroll_->show();
  }
  showLegend(!result.methods.empty());
  plot_->rescaleAxes();
  // A margin, so that the points at the ends and the extremes are not on the frame.
  for (QCPAxis* axis : {plot_->xAxis, plot_->yAxis}) {
    const QCPRange r = axis->range();
    const double pad = r.size() > 0 ? 0.05 * r.size() : 0.5;
    axis->setRange(r.lower - pad, r.upper + pad);
  }
  drawMarks();
}

void SweepPlot::setCurrentValue(std::optional<double> value) {
  current_ = value;
  drawMarks();
}

void SweepPlot::setOptimum(std::optional<SweepOptimum> optimum) {
  optimum_ = std::move(optimum);
  drawMarks();
}

namespace {

// A vertical line at x = `value` with a label at the top of the axes (`row` 0) or a line lower
// (`row` 1), on the side of the line with more room.
QCPItemStraightLine* markLine(QCustomPlot* plot, double value, const QPen& pen,
                              const QString& label, int row) {
  auto* line = new QCPItemStraightLine(plot);
  line->point1->setCoords(value, 0);
  line->point2->setCoords(value, 1);
  line->setPen(pen);
  auto* text = new QCPItemText(plot);
  text->position->setTypeX(QCPItemPosition::ptPlotCoords);
  text->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
  text->position->setCoords(value, 0.13 * row);
  const bool rightHalf = value > plot->xAxis->range().center();
  text->setPositionAlignment(Qt::AlignTop | (rightHalf ? Qt::AlignRight : Qt::AlignLeft));
  text->setPadding(QMargins(4, 2, 4, 2));
  text->setText(label);
  text->setColor(pen.color().darker(120));
  text->setBrush(QColor(255, 255, 255, 210));
  return line;
}

}  // namespace

void SweepPlot::drawMarks() {
  plot_->clearItems();
  currentLine_ = nullptr;
  optimumLine_ = nullptr;
  optimumPoint_ = nullptr;
  if (!key_.empty()) {
    const QString key = QString::fromStdString(key_);
    // The current value's label at the top, the optimum's a line lower, so that near each other
    // they do not cover each other.
    if (current_)
      currentLine_ = markLine(plot_, *current_, QPen(QColor(90, 90, 100), 1.2, Qt::DashLine),
                              tr("now %1 = %2").arg(key).arg(*current_, 0, 'g', 6), 0);
    if (optimum_ && optimum_->key == key_) {
      const QColor green(0, 140, 60);
      optimumLine_ = markLine(
          plot_, optimum_->value, QPen(green, 1.6),
          tr("optimum (%1) %2").arg(methodName(optimum_->method)).arg(optimum_->value, 0, 'g', 6),
          1);
      if (optimum_->metric == metric_) {
        optimumPoint_ = new QCPItemTracer(plot_);
        optimumPoint_->setGraph(nullptr);
        optimumPoint_->position->setCoords(optimum_->value, optimum_->objective);
        optimumPoint_->setStyle(QCPItemTracer::tsCircle);
        optimumPoint_->setSize(11);
        optimumPoint_->setPen(QPen(green, 2));
        optimumPoint_->setBrush(QColor(0, 140, 60, 90));
      }
    }
  } else {
    // No sweep yet: what to do, where the lines will be.
    auto* hint = new QCPItemText(plot_);
    hint->position->setType(QCPItemPosition::ptAxisRectRatio);
    hint->position->setCoords(0.5, 0.5);
    hint->setText(
        tr("No sweep yet: choose a parameter, its range, the methods and the metric,\n"
           "then Run: a line per method, the metric against the parameter"));
    hint->setColor(QColor(110, 110, 120));
  }
  plot_->replot();
}

void SweepPlot::exportTo(const QString& file, QSize size) const {
  exportPlot(file, *plot_, size.isEmpty() ? plot_->size() : size);
}

}  // namespace trajlab
