#pragma once
// Live plots of the planned motion, stacked with one shared time axis: joint position, velocity,
// acceleration and path error against time, with knot lines, block shading, impulse arrows (δ)
// and the time cursor. Several methods overlay in their colours with a legend.

#include <QFont>
#include <QStringList>
#include <QTimer>
#include <QWidget>
#include <map>
#include <memory>
#include <tuple>
#include <utility>
#include <vector>

#include "plan/method_id.h"
#include "plots/impulse_labels.h"

class QCustomPlot;
class QCPAxisRect;
class QCPGraph;
class QCPItemLine;
class QCPItemText;
class QCPLegend;
class QCPTextElement;
class QMouseEvent;

namespace trajlab {

struct PlanSet;
struct PlanResult;
struct ShownSimulation;
struct SimulationResult;

class PlotPanel : public QWidget {
  Q_OBJECT
 public:
  enum Row { Position, Velocity, Acceleration, PathError, RowCount };
  static constexpr int kCartesian = 2;  // "joint" index of the Cartesian error in the PathError row

  explicit PlotPanel(QWidget* parent = nullptr);

  void setPlans(std::shared_ptr<const PlanSet> plans);
  // The simulated motion of the current method over its planned curves: actual θ and θ̇, and in
  // the path-error row the tracking error |θ_actual − θ_planned| per joint (ignored when it is of
  // other plans than those shown).
  void setSimulation(std::shared_ptr<const ShownSimulation> simulation);
  // The simulated series: row Position/Velocity (actual) or PathError (tracking error), joint 0/1.
  // Null when not shown.
  QCPGraph* simulatedGraph(Row row, int joint) const;
  // The overlaid methods' simulated tracking-error graphs (two per method: θ1, θ2).
  const std::vector<QCPGraph*>& simulatedOverlayGraphs() const { return simulatedOverlays_; }
  void setTime(double t);  // [s]
  void resetView();        // whole trajectory, every row fitted
  // Presentation mode: lines `scale` times thicker and the axes' fonts `scale` times larger
  // (1: as drawn normally), for this and every later plot.
  void setPresentationScale(double scale);
  double presentationScale() const { return presentationScale_; }
  // Exports the stacked plots (PNG/PDF/SVG by extension); throws Error.
  void exportTo(const QString& file) const;

  // The plotted series of one method: joint 0/1, or kCartesian in the PathError row. Null if not
  // shown.
  QCPGraph* graph(Row row, Method method, int joint) const;
  QCustomPlot* plot() const { return plot_; }
  // What is drawn, for tests: the joint-limit lines (joint, value [deg]) in the position row, the
  // number of δ arrows (every shown method) and the texts of the δ labels (the current method's,
  // one per knot or merged where they would crowd: plots/impulse_labels.h).
  const std::vector<std::pair<int, double>>& limitLines() const { return limitLines_; }
  int impulseArrows() const { return impulseArrows_; }
  // The current method's first exceedances of robot.limits marked: (row, joint, time [s]) in the
  // velocity or acceleration row.
  const std::vector<std::tuple<int, int, double>>& rateLimitMarks() const {
    return rateLimitMarks_;
  }
  const QStringList& impulseLabels() const { return impulseLabels_; }
  // The continuity marks under the acceleration row: (knot k, "C0" or "C1") for every knot the
  // current method does not pass in C2 (C0: the velocity jumps, an impulse; C1: the acceleration
  // jumps), as many as fit.
  const std::vector<std::pair<int, QString>>& continuityMarks() const { return continuityMarks_; }

 protected:
  void resizeEvent(QResizeEvent* event) override;

 signals:
  void timeRequested(double t);  // the user clicked a time

 private:
  void addMethod(const PlanResult& result, const PlanSet& plans, bool overlay);
  // One method's simulated series: actual θ and θ̇ and the tracking error (`current`), or the
  // tracking error alone (an overlaid method); coloured by method when `overlay`.
  void addSimulated(const SimulationResult& simulation, const PlanResult& plan, bool current,
                    bool overlay);
  void addMarksAndCursor();  // of plans_
  void addMarks(const PlanSet& plans);
  void addLimits(const PlanSet& plans, const QFont& small);
  void addRateLimits(const PlanSet& plans, const QFont& small);
  void addImpulses(const PlanSet& plans, const QFont& small);
  void addContinuity(const PlanSet& plans, const QFont& small);
  void placeImpulseLabels();  // after each layout: the labels of impulseMarks_
  void fitRows(bool keepTime);
  void showNote();  // the plans' note, and a line for the simulated curves when shown
  void showValuesAt(QMouseEvent* event);

  QCustomPlot* plot_;
  QCPAxisRect* rows_[RowCount];
  QCPLegend* legend_;
  QCPTextElement* styleNote_;  // the joint limits, and the line styles when methods are overlaid
  QString overlayNote_;
  QString plansNote_;  // styleNote_'s text for the plans, without the simulation's line
  QCPItemLine* cursor_[RowCount] = {};
  std::map<std::tuple<int, int, int>, QCPGraph*> graphs_;  // (row, method, joint)
  std::shared_ptr<const PlanSet> plans_;
  std::map<std::pair<int, int>, QCPGraph*> simulated_;  // the current method's, by (row, joint)
  std::vector<QCPGraph*> simulatedOverlays_;            // the overlaid methods' tracking errors
  std::vector<std::pair<int, double>> limitLines_;
  std::vector<std::tuple<int, int, double>> rateLimitMarks_;
  int impulseArrows_ = 0;
  double presentationScale_ = 1;
  QStringList impulseLabels_;
  std::vector<ImpulseMark> impulseMarks_;   // the current method's jumps [°/s]
  std::vector<QCPItemText*> impulseTexts_;  // their labels, owned by the plot
  QFont impulseFont_;
  std::vector<std::pair<int, QString>> continuityMarks_;
  double impulseExtent_ = 0;  // |y| reached by the δ arrows in the acceleration row [deg/s²]
  double time_ = 0;
  bool userZoomed_ = false;
  QPoint pressAt_;
  QTimer remark_;  // after a resize: the marks again, spaced for the new width
};

}  // namespace trajlab
