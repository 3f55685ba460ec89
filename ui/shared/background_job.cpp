#include "shared/background_job.h"

#include <QCoreApplication>

#include "shared/display_units.h"

namespace trajlab {

std::shared_ptr<CancelToken> queuedProgressToken(QObject* context,
                                                 std::function<void(double)> onProgress) {
  return std::make_shared<CancelToken>([context, onProgress](double fraction) {
    QMetaObject::invokeMethod(
        context, [onProgress, fraction] { onProgress(fraction); }, Qt::QueuedConnection);
  });
}

void drainWorkers(QThreadPool& pool, const int& pending) {
  while (pending > 0) {
    pool.waitForDone();
    QCoreApplication::processEvents();
  }
}

BackgroundJob::BackgroundJob(QObject* parent) : QObject(parent) {
  // Two threads, so that a new run never waits behind a cancelled one still finishing its step.
  pool_.setMaxThreadCount(2);
}

BackgroundJob::~BackgroundJob() {
  ++generation_;
  if (token_) token_->cancel();
  pool_.waitForDone();
}

void BackgroundJob::start(Work work) {
  if (token_) token_->cancel();  // overtaken
  const unsigned generation = ++generation_;
  auto token = queuedProgressToken(this, [this, generation](double fraction) {
    if (generation == generation_) emit progress(fraction);
  });
  const bool wasBusy = busy();
  token_ = token;
  if (!wasBusy) emit busyChanged(true);
  emit progress(0);
  ++pending_;
  pool_.start([this, generation, token, work] {
    // The result as a call to make in the GUI thread.
    std::function<void()> result;
    try {
      result = work(token.get());
    } catch (const Cancelled&) {
      result = [this] { emit cancelled(); };
    } catch (const std::exception& e) {
      const QString message = inDisplayUnits(e.what());
      result = [this, message] { emit failed(message); };
    }
    QMetaObject::invokeMethod(
        this,
        [this, generation, result] {
          --pending_;
          if (held_)
            heldResults_.emplace_back(generation, result);
          else
            deliver(generation, result);
        },
        Qt::QueuedConnection);
  });
}

void BackgroundJob::cancel() {
  if (!token_) return;
  token_->cancel();
  ++generation_;  // whatever it still delivers is dropped
  finish();
  emit cancelled();
}

void BackgroundJob::deliver(unsigned generation, const std::function<void()>& result) {
  if (generation != generation_) return;  // overtaken or cancelled
  finish();
  result();
}

void BackgroundJob::holdResults(bool hold) {
  held_ = hold;
  if (hold) return;
  // The held results in the order they came back (all but the newest run's are dropped).
  const auto results = std::exchange(heldResults_, {});
  for (const auto& [generation, result] : results) deliver(generation, result);
}

void BackgroundJob::finish() {
  token_.reset();
  emit busyChanged(false);
}

void BackgroundJob::waitForIdle() {
  drainWorkers(pool_, pending_);
}

}  // namespace trajlab
