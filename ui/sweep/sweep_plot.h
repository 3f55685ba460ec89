#pragma once
// The plot of a sweep: one metric against the swept value, one graph per method (its colour, a
// legend with the method names). A value where a method cannot run is a gap in its graph, and the
// reasons are listed below the plot. Two marks on the swept key's axis: the scenario's current
// value (a grey dashed line) and the optimiser's answer (a green line, and a point at its objective
// when the optimised metric is the one plotted). `qcustomplot.h` is included only in the .cpp.

#include <QString>
#include <QStringList>
#include <QWidget>
#include <optional>
#include <string>

#include "tune/sweep.h"

class QCustomPlot;
class QCPItemStraightLine;
class QCPItemTracer;
class QLabel;
class QScrollArea;

namespace trajlab {

// The optimiser's answer as the sweep plot marks it.
struct SweepOptimum {
  std::string key;     // the key it varied
  Method method;       // the method it planned
  double value = 0;    // the best value, in the key's unit
  std::string metric;  // the metric it minimised
  double objective = 0;
};

class SweepPlot : public QWidget {
  Q_OBJECT
 public:
  explicit SweepPlot(QWidget* parent = nullptr);

  // Shows `metric` (a metric path, tune/metric_path.h) of every method of `result`; an empty
  // result clears the plot.
  void setResult(const SweepResult& result, const std::string& metric);
  void clear();

  // The marks: the scenario's value of the swept key (none: not marked) and the optimiser's
  // answer (none: not marked). Each is drawn while the plot shows a sweep of its key.
  void setCurrentValue(std::optional<double> value);
  void setOptimum(std::optional<SweepOptimum> optimum);

  // The plot as an image by the file's extension (shared/image_export.h: PNG at twice the pixels,
  // PDF, SVG), `size` in logical pixels (empty: the plot's own), written atomically. Throws Error
  // naming the file for an unknown extension ("unknown image format '.txt' (use .png, .pdf or
  // .svg)") or a file that cannot be written.
  void exportTo(const QString& file, QSize size = {}) const;

  QCustomPlot* plot() const { return plot_; }
  // The errors listed below the plot, one line each ("cubic at knots.segments = 1: …").
  const QStringList& errors() const { return errors_; }
  // The marks drawn, null when not drawn: the current value's line, the optimum's line and its
  // point (x the value, y the objective).
  QCPItemStraightLine* currentLine() const { return currentLine_; }
  QCPItemStraightLine* optimumLine() const { return optimumLine_; }
  QCPItemTracer* optimumPoint() const { return optimumPoint_; }

 private:
  void showLegend(bool shown);

  QCustomPlot* plot_;
  QLabel* errorList_;
  QScrollArea* errorScroll_;  // holds errorList_; hidden without errors
  QStringList errors_;
  std::string key_, metric_;  // of the sweep shown (empty: none)
  std::optional<double> current_;
  std::optional<SweepOptimum> optimum_;
  QCPItemStraightLine* currentLine_ = nullptr;
  QCPItemStraightLine* optimumLine_ = nullptr;
  QCPItemTracer* optimumPoint_ = nullptr;

  void drawMarks();  // of current_ and optimum_, on the sweep shown
};

}  // namespace trajlab
