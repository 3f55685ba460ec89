#pragma once
// The paper's Table 2 as a Qt model: a row per method of a PlanTable (in its order), its value
// columns generated from core's metric column schema (kWindowColumns, each showing its geometric
// twin under the geometric error definition), between the overlay tick and the method's name
// before them and the weakest knot, the joint limits and a line about the method after them.
// DisplayRole is the text shown, SortRole the number a column sorts by (none where the method
// cannot run); ReasonRole says, on every column of a row, why its method cannot run. The best
// value of each column (the smallest; for smoothness the strongest) is bold on green. Against the
// paper, a value cell shows ours − the paper's, green within 5 %, orange beyond 15 %.

#include <array>
#include <iterator>
#include <memory>
#include <set>
#include <vector>

#include "metrics/metric_columns.h"
#include "shared/cell_table_model.h"

namespace trajlab {

struct MethodOutcome;
struct PlanTable;
struct ShownSimulation;

class ComparisonModel : public CellTableModel {
  Q_OBJECT
 public:
  // The columns; the value columns are kWindowColumns, from FirstValue on, in their order.
  enum Column : int {
    Show,  // the overlay tick (check state), the method's colour
    Name,
    FirstValue,
    Smooth = FirstValue + static_cast<int>(std::size(kWindowColumns)),  // the weakest knot
    Limits,                                                             // both joints' limits
    About,
    ColumnCount
  };
  // The joint the value columns show.
  enum JointChoice { Joint1, Joint2, WorseJoint };

  // What the table shows.
  struct Shown {
    std::shared_ptr<const PlanTable> table{};
    // Tracked metrics, shown where `tracked` is set and the simulation is of this very table
    // (held only then).
    std::shared_ptr<const ShownSimulation> simulation{};
    JointChoice joint = Joint2;
    bool geometric = false;  // the geometric path error (distance to the path) for the errors
    bool tracked = false;    // the simulated SCARA's values where there are some
    bool stale = false;      // the values of an older scenario: greyed, no best highlighted
    // The value cells show ours − the paper's Table 2 (its θ2, time-synchronous values: the
    // choices of joint and definition are the caller's to match), coloured by how close; sorted
    // still by ours; no best highlighted.
    bool againstPaper = false;
  };

  explicit ComparisonModel(QObject* parent = nullptr);

  // Shows `shown` (in place when the methods are the same, else a reset).
  void show(Shown shown);
  const Shown& shown() const { return shown_; }
  // The methods ticked for the overlay; a tick in the Show column changes them too.
  const std::set<Method>& overlay() const { return overlay_; }
  void setOverlay(std::set<Method> methods);

  // The column of a kWindowColumns id (-1 for another id).
  static int columnOf(MetricId id);
  // The metric of a value column, as the definition chosen shows it (its geometric twin under
  // the geometric definition).
  MetricId metricAt(int column) const;

  // The metrics row `row` shows (planned or tracked), null where its method cannot run.
  const Metrics* metrics(int row) const;
  // Whether row `row` shows the tracked values of the simulated SCARA.
  bool showsTracked(int row) const;
  // How far joint `joint`'s planned motion of row `row` leaves the joint's limits [deg], 0 within
  // (core's Metrics: JointMetrics::limitExcess).
  double limitExcessDeg(int row, int joint) const;
  // How many of the scenario's rate limits (robot.limits) row `row`'s planned motion exceeds; the
  // Limits cell then shows ⚠ and lists them in its tooltip.
  int rateLimitsExceeded(int row) const;
  // How many rows have values.
  int plannedCount() const;

  // The Show column: a check state, the method's colour, ticked ones sorted first.
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;

 signals:
  // A tick in the Show column changed overlay().
  void overlayChanged();

 private:
  // What a row shows beyond its cells.
  struct RowMetrics {
    const Metrics* metrics = nullptr;  // planned or tracked; null: cannot run here
    bool tracked = false;
    std::array<double, 2> limitExcessDeg{};
    int ratesExceeded = 0;
  };

  // The value columns' headers: the metrics as the definition chosen shows them.
  void setValueHeaders();
  Row makeRow(const MethodOutcome& outcome, int index, RowMetrics& shown) const;
  Cell valueCell(const Metrics& m, int column) const;
  Cell paperCell(const Metrics& m, int column, Method method) const;
  void markBest(std::vector<Row>& rows) const;

  Shown shown_;
  std::set<Method> overlay_;
  std::vector<RowMetrics> metrics_;  // per row
};

}  // namespace trajlab
