#pragma once
// Knots needed per method for the same accuracy (core/tune/knots_needed.h): for a tolerance the
// user sets on the maximum Cartesian path error (time-synchronous or geometric) and the
// scenario's s, the segment count n each method needs, its errors at n and n − 1 and whether n is
// proven the smallest; a method that cannot meet it says why. The search runs in a worker
// (shared/background_job.h) with progress and Cancel, only while the view is shown, and starts
// again (the run under way cancelled) when the scenario or the goal changes. A CellTableModel
// behind a SortLastProxy in a QTableView with a ReasonDelegate, as Table 2.

#include <QWidget>
#include <optional>
#include <vector>

#include "scenario/scenario.h"
#include "tune/knots_needed.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableView;

namespace trajlab {

class BackgroundJob;
class CellTableModel;
class SortLastProxy;

class KnotsNeededView : public QWidget {
  Q_OBJECT
 public:
  enum Column { Name, Segments, ErrorAtN, ErrorBelow, Smallest, Plans, ColumnCount };

  explicit KnotsNeededView(QWidget* parent = nullptr);

  // The scenario as planned; none: nothing planned yet.
  void setScenario(const std::optional<Scenario>& scenario);
  void setGoal(const AccuracyGoal& goal);  // tolerance [cm] and error kind
  AccuracyGoal goal() const;

  // The answers as a table: the cells (a row per method, in table order), and the view showing
  // them sorted.
  CellTableModel* model() const { return model_; }
  QTableView* view() const { return view_; }
  BackgroundJob* job() const { return job_; }
  QString status() const;  // the line above the table: searching, done, cancelled, failed
  // The answers shown (empty while searching or before the first search).
  const std::vector<MethodKnots>& answers() const { return answers_; }

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void goalChanged();
  void search();  // starts the search on scenario_ and the goal, cancelling the one under way
  void showAnswers(const std::vector<MethodKnots>& answers);

  std::optional<Scenario> scenario_;
  bool stale_ = true;  // the scenario or the goal changed since the last search started
  std::vector<MethodKnots> answers_;
  QDoubleSpinBox* tolerance_;
  QComboBox* error_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QLabel* status_;
  CellTableModel* model_;
  SortLastProxy* proxy_;
  QTableView* view_;
  BackgroundJob* job_;
};

}  // namespace trajlab
