#pragma once
// The plot of a two-parameter sweep: one metric over the grid of the two keys, a heat map panel
// per method shown (the first key across, the second up), one colour scale for all with the
// metric and its unit (logarithmic when the values span more than two decades). Each panel marks
// its method's minimum (a ring at the cell, its value and the point in the panel's title); a point
// where the method cannot run is left blank. `qcustomplot.h` is included only in the .cpp.

#include <QSize>
#include <QString>
#include <QWidget>
#include <optional>
#include <string>
#include <vector>

#include "tune/sweep.h"

class QCustomPlot;

namespace trajlab {

class SweepHeatMap : public QWidget {
  Q_OBJECT
 public:
  explicit SweepHeatMap(QWidget* parent = nullptr);

  // Shows `metric` (tune/metric_path.h) of the methods `shown` of `result` (a two-parameter
  // sweep), in that order; every method of the result when `shown` is empty. Methods the result
  // does not hold are left out.
  void setResult(const SweepResult& result, const std::string& metric,
                 const std::vector<Method>& shown = {});

  // The panels drawn: each method with its minimum (none where it runs at no point).
  struct Panel {
    Method method;
    std::optional<SweepMinimum> minimum;
  };
  const std::vector<Panel>& panels() const { return panels_; }
  // The colour scale's label ("max_path_error_cm [cm]").
  const QString& scaleLabel() const { return scaleLabel_; }

  // The heat map as an image by the file's extension, as SweepPlot::exportTo writes it.
  void exportTo(const QString& file, QSize size = {}) const;

  QCustomPlot* plot() const { return plot_; }

 private:
  QCustomPlot* plot_;
  std::vector<Panel> panels_;
  QString scaleLabel_;
};

}  // namespace trajlab
