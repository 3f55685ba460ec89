#include "sweep/sweep_job.h"

#include <QCoreApplication>
#include <functional>

#include "shared/display_units.h"

namespace trajlab {

SweepJob::SweepJob(QObject* parent) : QObject(parent) {
  // Two threads, so that a new run never waits behind a cancelled one still finishing its value.
  pool_.setMaxThreadCount(2);
}

SweepJob::~SweepJob() {
  ++generation_;
  if (token_) token_->cancel();
  pool_.waitForDone();
}

template <typename Work>
void SweepJob::start(Work work) {
  if (token_) token_->cancel();  // overtaken
  const unsigned generation = ++generation_;
  auto token = std::make_shared<CancelToken>([this, generation](double fraction) {
    QMetaObject::invokeMethod(
        this,
        [this, generation, fraction] {
          if (generation == generation_) emit progress(fraction);
        },
        Qt::QueuedConnection);
  });
  const bool wasBusy = busy();
  token_ = token;
  if (!wasBusy) emit busyChanged(true);
  emit progress(0);
  ++pending_;
  pool_.start([this, generation, token, work] {
    // The result as a call to make in the GUI thread.
    std::function<void()> deliver;
    try {
      deliver = work(token.get());
    } catch (const Cancelled&) {
      deliver = [this] { emit cancelled(); };
    } catch (const std::exception& e) {
      const QString message = inDisplayUnits(e.what());
      deliver = [this, message] { emit failed(message); };
    }
    QMetaObject::invokeMethod(
        this,
        [this, generation, deliver] {
          --pending_;
          if (generation != generation_) return;  // overtaken or cancelled
          finish();
          deliver();
        },
        Qt::QueuedConnection);
  });
}

void SweepJob::startSweep(const Scenario& base, const std::string& source, const SweepSpec& spec) {
  start([this, base, source, spec](const CancelToken* token) -> std::function<void()> {
    auto result = std::make_shared<SweepResult>(sweep(base, source, spec, {}, token));
    return [this, result] { emit sweepDone(*result); };
  });
}

void SweepJob::startOptimize(const Scenario& base, const std::string& source,
                             const OptimizeSpec& spec) {
  start([this, base, source, spec](const CancelToken* token) -> std::function<void()> {
    auto result = std::make_shared<OptimizeResult>(optimize(base, source, spec, token));
    return [this, result] { emit optimizeDone(*result); };
  });
}

void SweepJob::cancel() {
  if (!token_) return;
  token_->cancel();
  ++generation_;  // whatever it still delivers is dropped
  finish();
  emit cancelled();
}

void SweepJob::finish() {
  token_.reset();
  emit busyChanged(false);
}

void SweepJob::waitForIdle() {
  while (pending_ > 0) {
    pool_.waitForDone();
    QCoreApplication::processEvents();
  }
}

}  // namespace trajlab
