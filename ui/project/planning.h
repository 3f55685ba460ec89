#pragma once
// Re-planning on every change: scenario → prepare → every method that can run (Table 2), the
// scenario's own method and the overlay methods among them; then, always in the background (it
// takes about 50 ms a method on the paper example), the shown methods are simulated. A request
// whose own method cannot run keeps the last valid plans on screen and reports why, while Table 2
// shows what every other method gives on the new scenario. Small plans run in the GUI thread; a
// plan predicted to take longer than a frame runs in the background, reports its progress and can
// be cancelled. A newer request cancels the one under way.

#include <QObject>
#include <QThreadPool>
#include <array>
#include <atomic>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <QString>

#include "pipeline/compare.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method_id.h"
#include "sim/servo_simulation.h"

namespace trajlab {

// One consistent set of results of the scenario's own method, shared read-only by every view.
struct PlanSet {
  explicit PlanSet(PreparedScenario p) : prepared(std::move(p)) {}
  PreparedScenario prepared;
  PlanResult main;                      // the scenario's own method
  std::vector<MethodOutcome> overlays;  // the other methods picked for the overlay
};

// Table 2 of one scenario: every method, planned or with the reason it cannot run.
struct PlanTable {
  Scenario scenario;  // as planned: a deviation spec resolved (PreparedScenario::scenario)
  std::vector<MethodOutcome> outcomes;
  Method own{};  // the scenario's own method
  bool paperExample =
      false;  // the scenario is the paper's Fig. 6 example (robot, path, knots, timing)
};

// The methods a PlanSet shows, run on the simulated SCARA (core/sim): the own method's, and one
// per overlay in the same order; empty where the simulation failed (error says why).
struct ShownSimulation {
  std::shared_ptr<const PlanSet> plans;  // what was simulated (compare with Planning::current())
  std::optional<SimulationResult> main;
  std::vector<std::optional<SimulationResult>> overlays;
  QString error;
  // Table 2 of the simulated motion: the tracked metrics of every method of `table` that ran
  // (filled by a second stage, after the shown methods; empty until then).
  std::shared_ptr<const PlanTable> table;
  std::map<Method, Metrics> tracked;
};

struct PlanRequest {
  Scenario scenario;
  std::vector<Method> overlay;  // methods to show besides the scenario's own
};

// What one request gave. `table` is null when the scenario itself is bad (prepare failed); `plans`
// is null when the scenario's own method cannot run, and `error` says why.
struct PlanAttempt {
  std::shared_ptr<const PlanSet> plans;
  std::shared_ptr<const PlanTable> table;
  QString error;
  double elapsedMs = 0;  // wall time
};

class Planning : public QObject {
  Q_OBJECT
 public:
  explicit Planning(QObject* parent = nullptr);
  ~Planning() override;

  void request(const PlanRequest& request);
  // Stops the background plan under way (the last valid result stays; error() says so, and
  // Table 2 is stale: its values are of an older scenario).
  void cancel();
  // Whether the newest request was cancelled (until the next one).
  bool cancelled() const { return cancelled_; }
  // The last valid plans (null before the first success).
  std::shared_ptr<const PlanSet> current() const { return current_; }
  // The simulation of current(), once it is done (null before; for older plans until then).
  std::shared_ptr<const ShownSimulation> simulation() const { return simulation_; }
  // Table 2 of the newest scenario that could be prepared; stale when the newest could not be.
  std::shared_ptr<const PlanTable> table() const { return table_; }
  bool tableIsStale() const { return tableStale_; }
  // Why the newest request failed, or "" when it succeeded.
  const QString& error() const { return error_; }
  bool busy() const { return busy_; }  // a background plan for the newest request is under way
  double lastElapsedMs() const { return lastElapsedMs_; }
  // Blocks until every worker is idle and the newest result (and its simulation) delivered (tests,
  // screenshots).
  void waitForIdle();

  // When Table 2's tracked values (every other method of the table on the simulated SCARA, after
  // the shown ones) are simulated: with every plan (Eager, the window's default, so that "tracked"
  // shows them at once), or only while a view shows them (OnDemand: no background work for them
  // otherwise).
  enum class TableSimulation { Eager, OnDemand };
  void setTableSimulation(TableSimulation policy) { tablePolicy_ = policy; }
  // A view shows (or no longer shows) the tracked Table 2. OnDemand: while wanted, every plan's
  // table is simulated, and the current one at once when it is not yet.
  void setTrackedTableWanted(bool wanted);

  // Plans predicted faster than this run right here (the paper example takes 3 … 12 ms).
  static constexpr double kSyncBudgetMs = 30;

 signals:
  void updated();                  // new result, or the newest request failed
  void simulated();                // simulation() is new
  void progress(double fraction);  // of the background plan under way, in [0, 1]
  void busyChanged(bool busy);

 private:
  void deliver(const PlanAttempt& attempt);
  void simulate(std::shared_ptr<const PlanSet> plans, std::shared_ptr<const PlanTable> table);
  void setBusy(bool busy);
  void learn(double elapsedMs, double work, const Scenario& scenario);

  std::optional<PlanRequest> last_;  // the newest request
  std::shared_ptr<const PlanSet> current_;
  std::shared_ptr<const PlanTable> table_;
  bool tableStale_ = false;
  bool cancelled_ = false;
  QString error_;
  double lastElapsedMs_ = 0;
  double msPerWork_;  // learned from the last plan: wall time per unit of plannedWork()
  std::atomic<unsigned> generation_{0};
  std::shared_ptr<CancelToken> running_;  // the newest background request's token
  std::shared_ptr<const ShownSimulation> simulation_;
  std::shared_ptr<CancelToken> simulating_;  // the simulation under way's token
  // The table of the newest simulate(), and whether that simulation includes its tracked values.
  std::shared_ptr<const PlanTable> simulatedTable_;
  bool simulatingTable_ = false;
  TableSimulation tablePolicy_ = TableSimulation::Eager;
  bool trackedWanted_ = false;
  bool busy_ = false;
  int pending_ = 0;
  QThreadPool pool_;
};

// The pure computation behind a request. Throws Error when the scenario cannot be prepared and
// Cancelled when `token` is cancelled; a method that cannot run is an outcome, not a throw.
PlanAttempt computePlanSet(const PlanRequest& request, const CancelToken* token = nullptr);

// Runs the methods `plans` shows on the simulated SCARA. Throws Cancelled when `token` is
// cancelled (checked between methods); a simulation that fails is reported in `error`.
ShownSimulation simulateShown(std::shared_ptr<const PlanSet> plans,
                              const CancelToken* token = nullptr);
// The second stage: `shown` with the tracked metrics of every method of `table` (the shown ones
// taken from `shown`, the others simulated). Throws Cancelled as simulateShown.
ShownSimulation simulateTable(const ShownSimulation& shown, std::shared_ptr<const PlanTable> table,
                              const CancelToken* token = nullptr);

// A cheap estimate of the work a request asks for (servo samples plus knots over every method),
// from which the planner predicts whether it fits in the GUI thread. A deviation knot spec counts
// as the knot search's whole scan budget (limits::kMaxDeviationScanWork): always the background.
double plannedWork(const Scenario& scenario);

}  // namespace trajlab
