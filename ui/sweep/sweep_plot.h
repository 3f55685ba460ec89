#pragma once
// The plot of a sweep: one metric against the swept value, one graph per method (its colour, a
// legend with the method names). A value where a method cannot run is a gap in its graph, and the
// reasons are listed below the plot. `qcustomplot.h` is included only in the .cpp.

#include <QString>
#include <QStringList>
#include <QWidget>
#include <string>

#include "tune/sweep.h"

class QCustomPlot;
class QLabel;
class QScrollArea;

namespace trajlab {

class SweepPlot : public QWidget {
  Q_OBJECT
 public:
  explicit SweepPlot(QWidget* parent = nullptr);

  // Shows `metric` (a metric path, tune/metric_path.h) of every method of `result`; an empty
  // result clears the plot.
  void setResult(const SweepResult& result, const std::string& metric);
  void clear();

  // The plot as an image by the file's extension (shared/image_export.h: PNG at twice the pixels,
  // PDF, SVG), `size` in logical pixels (empty: the plot's own), written atomically. Throws Error
  // naming the file for an unknown extension ("unknown image format '.txt' (use .png, .pdf or
  // .svg)") or a file that cannot be written.
  void exportTo(const QString& file, QSize size = {}) const;

  QCustomPlot* plot() const { return plot_; }
  // The errors listed below the plot, one line each ("cubic at knots.segments = 1: …").
  const QStringList& errors() const { return errors_; }

 private:
  QCustomPlot* plot_;
  QLabel* errorList_;
  QScrollArea* errorScroll_;  // holds errorList_; hidden without errors
  QStringList errors_;
};

}  // namespace trajlab
