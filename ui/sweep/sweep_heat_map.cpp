#include "sweep/sweep_heat_map.h"

#include <qcustomplot.h>

#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "shared/image_export.h"
#include "shared/method_text.h"
#include "tune/metric_path.h"
#include "tune/swept_key.h"

namespace trajlab {

namespace {

// A perceptually even scale from dark (small) to light (large), so that the minimum is the
// darkest cell (the viridis colours at five stops).
QCPColorGradient evenGradient() {
  QCPColorGradient g;
  g.setColorStopAt(0.0, QColor(68, 1, 84));
  g.setColorStopAt(0.25, QColor(59, 82, 139));
  g.setColorStopAt(0.5, QColor(33, 145, 140));
  g.setColorStopAt(0.75, QColor(94, 201, 98));
  g.setColorStopAt(1.0, QColor(253, 231, 37));
  g.setNanHandling(QCPColorGradient::nhTransparent);
  return g;
}

// Above this ratio of the largest value to the smallest, the colour scale is logarithmic.
constexpr double kLogRatio = 100;

// Cell i of n values from `front` to `back`, where the map draws it (evenly spaced).
double cellAt(const std::vector<double>& values, size_t i) {
  if (values.size() < 2) return values.front();
  return std::lerp(values.front(), values.back(), static_cast<double>(i) / (values.size() - 1));
}

// The map's range of a key: its ends, or around a single value when they coincide.
QCPRange keyRange(const std::vector<double>& values) {
  if (values.front() == values.back()) return {values.front() - 0.5, values.front() + 0.5};
  return {values.front(), values.back()};
}

}  // namespace

SweepHeatMap::SweepHeatMap(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  plot_->setMinimumHeight(220);
  layout->addWidget(plot_, 1);
}

void SweepHeatMap::setResult(const SweepResult& result, const std::string& metric,
                             const std::vector<Method>& shown) {
  // A fresh layout: the panels' grid, then the colour scale to its right.
  plot_->clearPlottables();
  plot_->clearItems();
  plot_->plotLayout()->clear();
  panels_.clear();
  scaleLabel_.clear();
  if (!result.twoKeys() || result.values.empty() || result.values2.empty()) {
    plot_->replot();
    return;
  }
  std::vector<size_t> methods;  // indices into result.methods
  for (size_t m = 0; m < result.methods.size(); ++m)
    if (shown.empty() ||
        std::find(shown.begin(), shown.end(), result.methods[m].method) != shown.end())
      methods.push_back(m);
  auto* grid = new QCPLayoutGrid;
  plot_->plotLayout()->addElement(0, 0, grid);
  auto* scale = new QCPColorScale(plot_);
  plot_->plotLayout()->addElement(0, 1, scale);
  plot_->plotLayout()->setColumnStretchFactor(1, 0.01);
  const std::string unit = metricUnit(metric);
  scaleLabel_ = QString::fromStdString(metric + (unit.empty() ? "" : " [" + unit + "]"));
  scale->setLabel(scaleLabel_);
  scale->setGradient(evenGradient());
  auto* margins = new QCPMarginGroup(plot_);
  scale->setMarginGroup(QCP::msTop | QCP::msBottom, margins);

  // A panel per method: a title, the map, the minimum's ring.
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(methods.size()))));
  const QString key = QString::fromStdString(result.key),
                key2 = QString::fromStdString(result.key2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (size_t k = 0; k < methods.size(); ++k) {
    const size_t m = methods[k];
    const Method method = result.methods[m].method;
    auto* panel = new QCPLayoutGrid;
    grid->addElement(static_cast<int>(k) / columns, static_cast<int>(k) % columns, panel);
    auto* title = new QCPTextElement(plot_);
    panel->addElement(0, 0, title);
    auto* rect = new QCPAxisRect(plot_);
    panel->addElement(1, 0, rect);
    panel->setRowStretchFactor(0, 0.01);
    rect->setMarginGroup(QCP::msTop | QCP::msBottom, margins);
    QCPAxis* x = rect->axis(QCPAxis::atBottom);
    QCPAxis* y = rect->axis(QCPAxis::atLeft);
    x->setLabel(key);
    y->setLabel(key2);
    auto* map = new QCPColorMap(x, y);
    map->setColorScale(scale);
    map->setInterpolate(false);
    map->data()->setSize(static_cast<int>(result.values.size()),
                         static_cast<int>(result.values2.size()));
    map->data()->setRange(keyRange(result.values), keyRange(result.values2));
    for (size_t i = 0; i < result.values.size(); ++i)
      for (size_t j = 0; j < result.values2.size(); ++j) {
        const nlohmann::ordered_json& row = result.row(m, i, j);
        double v = nan;
        if (!row.contains("error")) try {
            v = metricValue(row, metric);
          } catch (const std::exception&) {
            // No such number: blank.
          }
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
        map->data()->setCell(static_cast<int>(i), static_cast<int>(j), v);
      }
    // The whole cells in view: half a cell beyond the first and the last centre.
    for (auto [axis, range, n] : {std::tuple{x, keyRange(result.values), result.values.size()},
                                  std::tuple{y, keyRange(result.values2), result.values2.size()}}) {
      const double half = n > 1 ? 0.5 * range.size() / static_cast<double>(n - 1) : 0;
      axis->setRange(range.lower - half, range.upper + half);
    }

    // The minimum: a ring at its cell, its value and point in the title.
    const std::optional<SweepMinimum> least = sweepMinimum(result, m, metric);
    panels_.push_back({method, least});
    QString heading = methodName(method);
    if (least) {
      heading +=
          tr(" — min %1 %2 at %3 = %4, %5 = %6")
              .arg(least->value, 0, 'g', 4)
              .arg(QString::fromStdString(unit), key,
                   QString::fromStdString(keyValueText(result.values[least->i], result.integer)),
                   key2,
                   QString::fromStdString(keyValueText(result.values2[least->j], result.integer2)));
      auto* ring = new QCPItemTracer(plot_);
      ring->setClipAxisRect(rect);
      ring->position->setAxes(x, y);
      ring->position->setCoords(cellAt(result.values, least->i), cellAt(result.values2, least->j));
      ring->setStyle(QCPItemTracer::tsCircle);
      ring->setSize(14);
      ring->setPen(QPen(Qt::white, 2.5));
      ring->setBrush(Qt::NoBrush);
      auto* dot = new QCPItemTracer(plot_);
      dot->setClipAxisRect(rect);
      dot->position->setAxes(x, y);
      dot->position->setCoords(ring->position->coords());
      dot->setStyle(QCPItemTracer::tsPlus);
      dot->setSize(8);
      dot->setPen(QPen(QColor(220, 20, 60), 2));
    } else {
      heading += tr(" — runs at no point");
    }
    title->setText(heading);
    title->setFont(font());
  }
  // A logarithmic scale when the values span more than two decades (methods a hundred times
  // apart would else share one dark colour).
  if (lo > 0 && hi / lo > kLogRatio) {
    scale->setDataScaleType(QCPAxis::stLogarithmic);
    scale->axis()->setTicker(QSharedPointer<QCPAxisTickerLog>::create());
    scaleLabel_ += tr(", logarithmic");
    scale->setLabel(scaleLabel_);
  }
  if (lo <= hi) scale->setDataRange(lo < hi ? QCPRange(lo, hi) : QCPRange(lo - 0.5, hi + 0.5));
  plot_->replot();
}

void SweepHeatMap::exportTo(const QString& file, QSize size) const {
  exportPlot(file, *plot_, size.isEmpty() ? plot_->size() : size);
}

}  // namespace trajlab
