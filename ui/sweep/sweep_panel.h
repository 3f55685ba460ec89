#pragma once
// The Sweep dock: one scenario key varied from A to B in N steps, the chosen methods compared at
// every value (core/tune/sweep.h) and one metric plotted against the key; with the second
// parameter ticked, a second key varied along each value of the first and the metric of one of
// the methods shown as a heat map over both (its minimum marked); and the optimiser
// (core/tune/optimize.h): the value in [A, B] that minimises the metric for one method, with an
// optional limit `metric <= value`, which Apply sets on the scenario as one undoable edit. Runs in
// a worker thread on a copy of the scenario (progress, Cancel): a sweep never changes it.

#include <QWidget>
#include <optional>
#include <string>

#include "tune/optimize.h"
#include "tune/sweep.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace trajlab {

class Project;
class SweepHeatMap;
class SweepJob;
class SweepPlot;

class SweepPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SweepPanel(Project* project, QWidget* parent = nullptr);

  // The controls, for tests.
  QComboBox* keyBox() const { return key_; }
  QDoubleSpinBox* fromBox() const { return from_; }
  QDoubleSpinBox* toBox() const { return to_; }
  QSpinBox* stepsBox() const { return steps_; }
  QListWidget* methodList() const { return methods_; }
  QComboBox* metricBox() const { return metric_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* cancelButton() const { return cancel_; }
  QProgressBar* progressBar() const { return progress_; }
  QLabel* statusLabel() const { return status_; }
  SweepPlot* sweepPlot() const { return plot_; }
  QCheckBox* secondBox() const { return useSecond_; }
  QComboBox* key2Box() const { return key2_; }
  QDoubleSpinBox* from2Box() const { return from2_; }
  QDoubleSpinBox* to2Box() const { return to2_; }
  QSpinBox* steps2Box() const { return steps2_; }
  QComboBox* mapMethodBox() const { return mapMethod_; }
  SweepHeatMap* heatMap() const { return heat_; }
  QComboBox* optimizeMethodBox() const { return optMethod_; }
  QCheckBox* limitBox() const { return useLimit_; }
  QComboBox* limitMetricBox() const { return limitMetric_; }
  QDoubleSpinBox* limitValueBox() const { return limitValue_; }
  QPushButton* optimizeButton() const { return optimize_; }
  QPushButton* applyButton() const { return apply_; }
  SweepJob* job() const { return job_; }

  // The last results (none before the first, or after a failed run).
  const std::optional<SweepResult>& lastSweep() const { return lastSweep_; }
  const std::optional<OptimizeResult>& lastOptimize() const { return lastOptimize_; }
  // The methods ticked, in the list's order.
  std::vector<Method> checkedMethods() const;
  // Ticks exactly `methods` (tests and the defaults).
  void checkMethods(const std::vector<Method>& methods);

 private:
  QWidget* buildSweepForm();
  // A swept key's controls in `box`: the key (starting at `initialKey`), and the returned row of
  // its from, to and steps, each following the key chosen.
  QWidget* buildKeyRange(QWidget* box, const QString& initialKey, QComboBox*& key,
                         QDoubleSpinBox*& from, QDoubleSpinBox*& to, QSpinBox*& steps);
  QWidget* buildOptimizeForm();
  void runSweep();
  void runOptimize();
  void applyOptimum();
  // The common keys' usual ranges into `from`, `to`.
  static void keyChosen(const QString& key, QDoubleSpinBox* from, QDoubleSpinBox* to);
  // Integers in `from`, `to` for an integer key (SweptKey::integer).
  void showKeyKind(const QString& key, QDoubleSpinBox* from, QDoubleSpinBox* to);
  void showSweep();  // lastSweep_ with lastMetric_: the line plot, or the heat map of two keys
  void setRunning(bool running);
  void showStatus(const QString& text, bool error);
  std::string source() const;  // the name the core's messages start with

  Project* project_;
  SweepJob* job_;
  QComboBox* key_;
  QDoubleSpinBox* from_;
  QDoubleSpinBox* to_;
  QSpinBox* steps_;
  QListWidget* methods_;
  QComboBox* metric_;
  QPushButton* run_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QLabel* status_;
  SweepPlot* plot_;
  QCheckBox* useSecond_;
  QComboBox* key2_;
  QDoubleSpinBox* from2_;
  QDoubleSpinBox* to2_;
  QSpinBox* steps2_;
  QComboBox* mapMethod_;  // the method the heat map shows
  SweepHeatMap* heat_;
  QComboBox* optMethod_;
  QCheckBox* useLimit_;
  QComboBox* limitMetric_;
  QDoubleSpinBox* limitValue_;
  QPushButton* optimize_;
  QPushButton* apply_;
  QLabel* optResult_;
  std::optional<SweepResult> lastSweep_;
  std::string lastMetric_;  // the metric lastSweep_ is plotted with
  std::optional<OptimizeResult> lastOptimize_;
  OptimizeSpec optimized_;  // of the last optimisation started
};

}  // namespace trajlab
