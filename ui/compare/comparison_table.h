#pragma once
// The paper's Table 2 for the current scenario, live: every method's path errors, velocities,
// accelerations, impulses, continuity and joint limits, for a chosen joint (or the worse of the
// two) and error definition. Sortable by any column; the best value of each column is
// highlighted; a method that cannot run says why in its row. The values are the planned motion's
// or, once simulated, the tracked motion's (the simulated SCARA under its servo). The first column
// picks the methods overlaid on the canvas and the plots; double-click makes a row current. On the
// paper's example the paper's own Table 2 is shown beside it, and the table can show each cell's
// difference from it. Tabs beside it: the paper's Table 1
// (operation counts, MC68000 time, real-time verdict) and the knots each method needs for the
// same accuracy, both for the same scenario.
//
// Table 2 is a ComparisonModel (the values) behind a SortLastProxy (the order: a header click
// sorts by that column's numbers, again reverses; the methods that cannot run stay last) in a
// QTableView whose ReasonDelegate writes why a method cannot run across that row's value columns.

#include <QWidget>
#include <memory>
#include <string>
#include <vector>

#include "compare/comparison_model.h"
#include "plan/method_id.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QTabWidget;
class QTableView;

namespace trajlab {

struct PlanTable;
struct ShownSimulation;

class CostTableView;
class KnotsNeededView;
class PaperTable;
class RankingChart;
class SortLastProxy;

class ComparisonTable : public QWidget {
  Q_OBJECT
 public:
  // The joint shown: Joint1, Joint2 (the paper's) or WorseJoint (the larger of the two per cell).
  using JointChoice = ComparisonModel::JointChoice;
  using enum ComparisonModel::JointChoice;

  explicit ComparisonTable(QWidget* parent = nullptr);

  // The newest table; `staleReason` non-empty: the newest scenario could not be planned at all,
  // so these are the last valid scenario's values (shown greyed, with the reason).
  void setTable(std::shared_ptr<const PlanTable> table, const QString& staleReason = {});
  // The simulated motion's metrics (Planning::simulation()), shown when the values choice is
  // "tracked".
  void setSimulation(std::shared_ptr<const ShownSimulation> simulation);
  enum ValuesChoice { PlannedValues, TrackedValues };
  void setValues(ValuesChoice values);
  std::vector<Method> overlay() const;  // in table order
  void setOverlay(const std::vector<Method>& methods);
  void setJoint(JointChoice joint);
  // On the paper's example: the value cells show ours − the paper's (θ2, time-synchronous: the
  // joint and definition choices are set so and held while it is on). Off elsewhere.
  void setAgainstPaper(bool on);
  QCheckBox* againstPaperChoice() const { return againstPaper_; }
  // Table 2: the values (a row per method, in the PlanTable's order), and the view showing them
  // through the sorting proxy (its rows in the order shown).
  ComparisonModel* model() const { return model_; }
  QTableView* view() const { return view_; }
  PaperTable* paperTable() const { return paper_; }
  CostTableView* costTable() const { return cost_; }
  KnotsNeededView* knotsNeeded() const { return knots_; }
  // The tabs: Table 2 (this table), Table 1 (costTable()), knots for an accuracy (knotsNeeded()).
  QTabWidget* tabs() const { return tabs_; }
  // "Time-scale to fit" (hidden where the scenario sets no robot.limits).
  QPushButton* fitButton() const { return fit_; }
  // The Table-2-like table as Markdown, exactly what `trajlab-cli compare SCENARIO --markdown
  // --joint J` prints for the joint chosen here (J = 1, 2 or worse; the planned motion and the
  // time-synchronous error whatever the other choices; the paper's rows not included).
  std::string markdown() const;
  // The table as a ranking chart, kept in step with it; the window places it (it needs height).
  RankingChart* ranking() const { return ranking_; }
  QString note() const;  // the line under the table (stale data, the joint not shown)

 signals:
  void overlayChanged();
  void methodActivated(trajlab::Method method);
  // The table shows the tracked values (true) or the planned ones.
  void trackedValuesShown(bool shown);
  // "Time-scale to fit": every time of the scenario's own method times k meets its tightest rate
  // limit exactly (metrics/limit_fit.h); the window applies it to the timing, undoably.
  void timeScaleRequested(double k);

 private:
  // Shows the newest data with the choices made; the note under the table from what it shows.
  void refill();
  QString noteText() const;
  void showFit();  // the time-scale-to-fit button, for the scenario's own method

  std::shared_ptr<const PlanTable> data_;
  std::shared_ptr<const ShownSimulation> simulation_;
  QString stale_;
  Method shownCurrent_{};  // the current method the view last scrolled to
  QComboBox* joint_;
  QComboBox* definition_;
  QComboBox* values_;        // planned, or tracked by the simulated SCARA
  QCheckBox* againstPaper_;  // ours − the paper's, shown on the paper's example only
  QPushButton* fit_;         // time-scale to fit, where robot.limits is set
  double fitScale_ = 0;      // the scale it applies (0: none)
  ComparisonModel* model_;
  SortLastProxy* proxy_;  // the order shown: none (the table's) until a header is clicked
  QTableView* view_;
  QLabel* note_;
  PaperTable* paper_;
  RankingChart* ranking_;  // one column of the table as bars
  CostTableView* cost_;
  KnotsNeededView* knots_;
  QTabWidget* tabs_;
};

}  // namespace trajlab
