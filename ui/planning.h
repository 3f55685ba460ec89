#pragma once
// Re-planning on every change: scenario → prepare → the scenario's method, the overlay methods and
// (when asked) every method for the comparison table. A request that failed keeps the last valid
// result on screen and reports why. Runs in the GUI thread while a plan takes less than a frame,
// else on a worker thread, where only the newest request is carried out.

#include <QObject>
#include <QThreadPool>
#include <atomic>
#include <memory>
#include <vector>

#include "pipeline/compare.h"

namespace trajlab {

// One consistent set of results, shared read-only by every view.
struct PlanSet {
  explicit PlanSet(PreparedScenario p) : prepared(std::move(p)) {}
  PreparedScenario prepared;
  PlanResult main;                      // the scenario's own method
  std::vector<MethodOutcome> overlays;  // the other methods picked for the overlay
  std::vector<MethodOutcome> table;     // every method (empty unless the table was asked for)
  double elapsedMs = 0;                 // wall time of this plan
};

struct PlanRequest {
  Scenario scenario;
  std::vector<Method> overlay;  // methods to show besides the scenario's own
  bool table = false;           // also plan every method for the comparison table
};

class Planning : public QObject {
  Q_OBJECT
 public:
  explicit Planning(QObject* parent = nullptr);
  ~Planning() override;

  void request(const PlanRequest& request);
  // The last valid result (null before the first success).
  std::shared_ptr<const PlanSet> current() const { return current_; }
  // Why the newest request failed, or "" when it succeeded.
  const QString& error() const { return error_; }
  // Blocks until the worker is idle and its result delivered (tests, screenshots).
  void waitForIdle();

  static constexpr double kSyncBudgetMs = 12;  // plans faster than this run in the GUI thread

 signals:
  void updated();  // new result, or the newest request failed

 private:
  void deliver(std::shared_ptr<const PlanSet> set, const QString& error);

  std::shared_ptr<const PlanSet> current_;
  QString error_;
  double lastElapsedMs_ = 0;
  std::atomic<unsigned> generation_{0};
  int pending_ = 0;
  QThreadPool pool_;
};

// The pure computation behind a request; throws Error when the scenario's method cannot be planned.
std::shared_ptr<const PlanSet> computePlanSet(const PlanRequest& request);

}  // namespace trajlab
