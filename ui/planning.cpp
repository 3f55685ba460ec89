#include "planning.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <algorithm>

#include "common/error.h"

namespace trajlab {

std::shared_ptr<const PlanSet> computePlanSet(const PlanRequest& request) {
  QElapsedTimer clock;
  clock.start();
  auto set = std::make_shared<PlanSet>(prepare(request.scenario));
  const Method own = request.scenario.planner.method;
  std::vector<Method> others;
  for (Method m : request.overlay)
    if (m != own) others.push_back(m);

  if (request.table) {
    set->table = compareMethods(set->prepared, everyMethod());
    for (const MethodOutcome& outcome : set->table) {
      if (outcome.method == own) {
        if (!outcome.result) throw Error(outcome.error);
        set->main = *outcome.result;
      } else if (std::find(others.begin(), others.end(), outcome.method) != others.end()) {
        set->overlays.push_back(outcome);
      }
    }
  } else {
    set->main = planMethod(set->prepared);
    set->overlays = compareMethods(set->prepared, others);
  }
  set->elapsedMs = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
  return set;
}

Planning::Planning(QObject* parent) : QObject(parent) {
  pool_.setMaxThreadCount(1);
}

Planning::~Planning() {
  generation_ += 1;  // whatever still runs is stale
  pool_.waitForDone();
}

void Planning::request(const PlanRequest& request) {
  const unsigned generation = ++generation_;
  // Fast enough: plan right here, the views update in the same event.
  if (lastElapsedMs_ < kSyncBudgetMs && pending_ == 0) {
    try {
      deliver(computePlanSet(request), {});
    } catch (const std::exception& e) {
      deliver(nullptr, QString::fromStdString(e.what()));
    }
    return;
  }
  // Slow: on the worker; a request overtaken by a newer one is skipped before it starts.
  ++pending_;
  pool_.start([this, request, generation] {
    std::shared_ptr<const PlanSet> set;
    QString error;
    if (generation == generation_) {
      try {
        set = computePlanSet(request);
      } catch (const std::exception& e) {
        error = QString::fromStdString(e.what());
      }
    }
    // Back in the GUI thread (the destructor waits for the pool, so `this` is alive here; an
    // event still queued when it is destroyed is dropped with it).
    QMetaObject::invokeMethod(
        this,
        [this, generation, set, error] {
          --pending_;
          if (generation == generation_) deliver(set, error);
        },
        Qt::QueuedConnection);
  });
}

void Planning::deliver(std::shared_ptr<const PlanSet> set, const QString& error) {
  if (set) {
    current_ = std::move(set);
    lastElapsedMs_ = current_->elapsedMs;
    error_.clear();
  } else {
    error_ = error;
  }
  emit updated();
}

void Planning::waitForIdle() {
  while (pending_ > 0) {
    pool_.waitForDone();
    QCoreApplication::processEvents();
  }
}

}  // namespace trajlab
