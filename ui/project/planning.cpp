#include "project/planning.h"

#include <QElapsedTimer>
#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "common/limits.h"
#include "path/path.h"
#include "pipeline/prepared_scenario.h"
#include "shared/background_job.h"
#include "shared/display_units.h"

namespace trajlab {

namespace {

// Before the first plan: a conservative wall time per unit of plannedWork() [ms] (the paper example
// measures about 1e-4 on this project's machine).
constexpr double kInitialMsPerWork = 1e-3;
// Background threads: the newest request never waits behind a cancelled one still finishing.
constexpr int kWorkerThreads = 4;

// The paper's Table 2 applies when everything but the planner is the Fig. 6 example's.
bool isPaperExample(const Scenario& scenario) {
  const Scenario paper = paperExample();
  Scenario same = scenario;
  same.name = paper.name;
  same.planner = paper.planner;
  same.viewJson = paper.viewJson;
  return same == paper;
}

}  // namespace

double plannedWork(const Scenario& scenario) {
  // A deviation spec plans one segment count after another until one meets the tolerance: its
  // stored n says nothing about that. Counted as the search's scan budget, so that it always runs
  // in the background (it can take seconds).
  if (scenario.knots.mode == KnotSpec::Mode::Deviation) return limits::kMaxDeviationScanWork;
  try {
    const Path path = scenario.path.build();
    const double knots = scenario.knots.mode == KnotSpec::Mode::Vertices
                             ? static_cast<double>(path.vertices().size())
                             : static_cast<double>(scenario.knots.segments) + 1;
    double duration = 0;
    switch (scenario.timing.mode) {
      case TimingSpec::Mode::Speed:
        duration = path.length() / scenario.timing.speed;
        break;
      case TimingSpec::Mode::Duration:
        duration = scenario.timing.duration;
        break;
      case TimingSpec::Mode::Equal:
        duration = (knots - 1) * scenario.timing.segmentTime;
        break;
      case TimingSpec::Mode::Taught:
        duration = scenario.timing.times.empty()
                       ? 0
                       : scenario.timing.times.back() - scenario.timing.times.front();
        break;
    }
    const double work = duration / scenario.servoPeriod + knots;
    return std::isfinite(work) && work > 0 ? work : 0;
  } catch (const std::exception&) {
    return 0;  // a bad path: prepare() refuses it at once
  }
}

PlanAttempt computePlanSet(const PlanRequest& request, const CancelToken* token) {
  QElapsedTimer clock;
  clock.start();
  PlanAttempt attempt;
  auto set = std::make_shared<PlanSet>(prepare(request.scenario, token));
  if (token) token->check();
  auto table = std::make_shared<PlanTable>();
  table->scenario = set->prepared.scenario;
  table->own = request.scenario.planner.method;
  table->paperExample = isPaperExample(request.scenario);
  table->outcomes = compareMethods(set->prepared, everyMethod(), token);
  for (const MethodOutcome& outcome : table->outcomes) {
    if (outcome.method == table->own) {
      if (outcome.result)
        set->main = *outcome.result;
      else
        attempt.error = inDisplayUnits(outcome.error);
    } else if (std::find(request.overlay.begin(), request.overlay.end(), outcome.method) !=
               request.overlay.end()) {
      set->overlays.push_back(outcome);
    }
  }
  if (attempt.error.isEmpty()) attempt.plans = std::move(set);
  attempt.table = std::move(table);
  attempt.elapsedMs = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
  return attempt;
}

ShownSimulation simulateShown(std::shared_ptr<const PlanSet> set, const CancelToken* token) {
  ShownSimulation shown;
  shown.plans = set;
  const PlanSet& plans = *set;
  // A simulation MuJoCo or the servo refuses (it diverges, too many steps) leaves that method
  // unsimulated and says why.
  const auto fail = [&](const std::exception& e) {
    if (shown.error.isEmpty()) shown.error = inDisplayUnits(e.what());
  };
  try {
    SimModel sim(plans.prepared.scenario);
    const auto run = [&](const PlanResult& plan) -> std::optional<SimulationResult> {
      if (token) token->check();
      try {
        return simulateServo(sim, plans.prepared, plan, token);
      } catch (const Error& e) {
        fail(e);
        return std::nullopt;
      }
    };
    shown.main = run(plans.main);
    for (const MethodOutcome& o : plans.overlays)
      shown.overlays.push_back(o.result ? run(*o.result) : std::nullopt);
  } catch (const Error& e) {  // the model itself
    fail(e);
  }
  return shown;
}

ShownSimulation simulateTable(const ShownSimulation& shown, std::shared_ptr<const PlanTable> table,
                              const CancelToken* token) {
  ShownSimulation full = shown;
  full.table = table;
  if (!table || !shown.plans) return full;
  const PlanSet& plans = *shown.plans;
  // The shown methods' runs are reused; every other method that was planned is simulated.
  if (shown.main) full.tracked[plans.main.settings.method] = shown.main->tracked;
  for (size_t i = 0; i < shown.overlays.size() && i < plans.overlays.size(); ++i)
    if (shown.overlays[i]) full.tracked[plans.overlays[i].method] = shown.overlays[i]->tracked;
  try {
    SimModel sim(plans.prepared.scenario);
    for (const MethodOutcome& o : table->outcomes) {
      if (!o.result || full.tracked.count(o.method)) continue;
      if (token) token->check();
      try {
        full.tracked[o.method] = simulateServo(sim, plans.prepared, *o.result, token).tracked;
      } catch (const Error& e) {
        if (full.error.isEmpty()) full.error = inDisplayUnits(e.what());
      }
    }
  } catch (const Error& e) {  // the model itself
    if (full.error.isEmpty()) full.error = inDisplayUnits(e.what());
  }
  return full;
}

Planning::Planning(QObject* parent) : QObject(parent), msPerWork_(kInitialMsPerWork) {
  pool_.setMaxThreadCount(kWorkerThreads);
}

Planning::~Planning() {
  generation_ += 1;  // whatever still runs is stale
  if (running_) running_->cancel();
  if (simulating_) simulating_->cancel();
  pool_.waitForDone();
}

void Planning::cancel() {
  if (!running_) return;
  running_->cancel();
  running_.reset();
  last_.reset();     // the same request again plans
  generation_ += 1;  // its result, if it still comes, is dropped
  error_ = tr("planning cancelled — showing the last valid result");
  tableStale_ = true;
  cancelled_ = true;
  setBusy(false);
  emit updated();
}

void Planning::request(const PlanRequest& request) {
  // The same request again (a view change re-plans what is planned): nothing to do, unless the
  // last one was cancelled.
  if (last_ && last_->scenario == request.scenario && last_->overlay == request.overlay) return;
  last_ = request;
  cancelled_ = false;
  if (running_) running_->cancel();  // overtaken
  running_.reset();
  const unsigned generation = ++generation_;
  const double work = plannedWork(request.scenario);
  // Predicted fast enough: plan right here, the views update in the same event.
  if (work * msPerWork_ < kSyncBudgetMs) {
    setBusy(false);
    PlanAttempt attempt;
    try {
      attempt = computePlanSet(request);
    } catch (const std::exception& e) {
      attempt.error = inDisplayUnits(e.what());
    }
    if (attempt.table) learn(attempt.elapsedMs, work, request.scenario);
    deliver(attempt);
    return;
  }
  // Slow: in the background, with progress and a token that a newer request or Cancel trips.
  auto token = queuedProgressToken(this, [this, generation](double fraction) {
    if (generation == generation_) emit progress(fraction);
  });
  running_ = token;
  ++pending_;
  setBusy(true);
  emit progress(0);
  pool_.start([this, request, generation, token, work] {
    PlanAttempt attempt;
    bool cancelled = false;
    try {
      token->check();
      attempt = computePlanSet(request, token.get());
    } catch (const Cancelled&) {
      cancelled = true;
    } catch (const std::exception& e) {
      attempt.error = inDisplayUnits(e.what());
    }
    // Back in the GUI thread (the destructor waits for the pool, so `this` is alive here; an
    // event still queued when it is destroyed is dropped with it).
    QMetaObject::invokeMethod(
        this,
        [this, generation, attempt, cancelled, work, request] {
          --pending_;
          if (cancelled || generation != generation_) return;
          running_.reset();
          if (attempt.table) learn(attempt.elapsedMs, work, request.scenario);
          setBusy(false);
          deliver(attempt);
        },
        Qt::QueuedConnection);
  });
}

void Planning::deliver(const PlanAttempt& attempt) {
  if (attempt.plans) {
    current_ = attempt.plans;
    lastElapsedMs_ = attempt.elapsedMs;
    simulate(current_, attempt.table);
  }
  if (attempt.table) table_ = attempt.table;
  tableStale_ = !attempt.table;
  error_ = attempt.error;
  emit updated();
}

void Planning::simulate(std::shared_ptr<const PlanSet> plans,
                        std::shared_ptr<const PlanTable> table) {
  // In the background, always; newer plans cancel it. The plans stay alive while it runs. First
  // the shown methods (the 3D view and the plots wait for them), then, when the policy or a view
  // asks for them, every other method of the table (Table 2's tracked values), each stage
  // delivered as it is done.
  if (simulating_) simulating_->cancel();
  auto token = std::make_shared<CancelToken>();
  simulating_ = token;
  simulatedTable_ = table;
  const bool withTable = tablePolicy_ == TableSimulation::Eager || trackedWanted_;
  simulatingTable_ = withTable;
  ++pending_;
  pool_.start([this, plans, table, token, withTable] {
    const auto deliverStage = [&](std::shared_ptr<const ShownSimulation> result, bool last) {
      QMetaObject::invokeMethod(
          this,
          [this, plans, result, last] {
            if (last) --pending_;
            if (!result || plans != current_) return;
            if (last) simulating_.reset();
            simulation_ = result;
            emit simulated();
          },
          Qt::QueuedConnection);
    };
    std::shared_ptr<const ShownSimulation> shown;
    try {
      shown = std::make_shared<const ShownSimulation>(simulateShown(plans, token.get()));
      deliverStage(shown, !withTable);
      if (!withTable) return;
      deliverStage(
          std::make_shared<const ShownSimulation>(simulateTable(*shown, table, token.get())), true);
    } catch (const Cancelled&) {
      deliverStage(nullptr, true);
    }
  });
}

void Planning::setTrackedTableWanted(bool wanted) {
  trackedWanted_ = wanted;
  // The current plans' table, simulated now unless that is done or under way.
  if (!wanted || simulatingTable_ || !current_ || !simulatedTable_) return;
  if (simulation_ && simulation_->table == simulatedTable_) return;
  simulate(current_, simulatedTable_);
}

void Planning::learn(double elapsedMs, double work, const Scenario& scenario) {
  // A deviation search's work is a bound, not an estimate: it would teach a rate far too small.
  if (scenario.knots.mode == KnotSpec::Mode::Deviation) return;
  // Averaged, so that one plan slowed down by a cancelled one still finishing does not send the
  // next small plan to the background.
  msPerWork_ = 0.5 * (msPerWork_ + elapsedMs / std::max(1.0, work));
}

void Planning::setBusy(bool busy) {
  if (busy == busy_) return;
  busy_ = busy;
  emit busyChanged(busy);
}

void Planning::waitForIdle() {
  drainWorkers(pool_, pending_);
}

}  // namespace trajlab
