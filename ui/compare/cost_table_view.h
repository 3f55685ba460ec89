#pragma once
// The paper's Table 1 for the current scenario (core/cost/cost_table.h, what `trajlab-cli cost`
// prints): per method TrajLab's operation counts for planning and evaluation (both joints, at the
// scenario's n and h evaluations per segment), the formula fitted to them, the paper's Table 1
// formula (one joint) and its counts for two joints, the time on the paper's 8 MHz MC68000, and
// the real-time verdict at the scenario's servo period. Sortable by any column (click a header);
// a method that cannot run at n says why across its row and sorts last. A CellTableModel behind a
// SortLastProxy in a QTableView with a ReasonDelegate, as Table 2.

#include <QWidget>
#include <memory>
#include <optional>

#include "scenario/scenario.h"

class QLabel;
class QSpinBox;
class QTableView;

namespace trajlab {

class CellTableModel;
class SortLastProxy;

class CostTableView : public QWidget {
  Q_OBJECT
 public:
  enum Column {
    Name,
    Planning,          // counted planning of all n segments, both joints ("123a 45m 6d")
    Evaluation,        // counted evaluation, h per segment, both joints
    Total,             // planning + evaluation
    PaperTotal,        // twice the paper's Table 1 counts at n and h
    Mc68000Ms,         // the total on the MC68000 [ms]
    PaperMc68000Ms,    // the paper's two-joint counts on the MC68000 [ms]
    PlanPerSegmentMs,  // planning one segment [ms]
    ServoStepUs,       // one servo evaluation [µs]
    CpuLoad,           // planning within the shortest segment + a servo step per period [%]
    RealTime,          // "yes" when the load is at most 100 %
    Formula,           // TrajLab's fitted formula, both joints
    PaperFormula,      // the paper's Table 1 formula, one joint
    ColumnCount
  };

  explicit CostTableView(QWidget* parent = nullptr);

  // Table 1 of `scenario` as planned (a deviation spec resolved: its n is knots.segments); none:
  // nothing planned yet. Recounted only when the scenario or h changes, and only while shown.
  void setScenario(const std::optional<Scenario>& scenario);
  void setEvaluations(int h);  // h evaluations per segment (default 10, as `cost`)

  // Table 1: the cells (a row per method, in table order), and the view showing them sorted.
  CellTableModel* model() const { return model_; }
  QTableView* view() const { return view_; }
  QString summary() const;  // the line above the table (n, h, servo period, shortest segment)

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void refill();

  std::optional<Scenario> scenario_;
  bool stale_ = true;  // scenario_ or h changed since the table was filled
  QSpinBox* evaluations_;
  QLabel* summary_;
  CellTableModel* model_;
  SortLastProxy* proxy_;
  QTableView* view_;
  QLabel* note_;
};

}  // namespace trajlab
