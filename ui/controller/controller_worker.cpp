#include "controller/controller_worker.h"

#include <QTimer>

#include "common/error.h"
#include "host/host_loop.h"
#include "link/byte_link.h"
#include "pipeline/prepared_scenario.h"
#include "shared/method_text.h"
#include "transport/stream_driver.h"

namespace trajlab {

namespace {

constexpr int kDrainIntervalMs = 250;  // between streams, how often the link is read [ms]

}  // namespace

ControllerWorker::ControllerWorker(std::shared_ptr<const std::atomic<int>> stopRequests,
                                   QObject* parent)
    : QObject(parent), stopRequests_(std::move(stopRequests)), idle_(new QTimer(this)) {
  idle_->setInterval(kDrainIntervalMs);
  connect(idle_, &QTimer::timeout, this, &ControllerWorker::drain);
}

ControllerWorker::~ControllerWorker() = default;

// --- The link ---

void ControllerWorker::open(const std::string& address) {
  if (driver_) close();
  try {
    driver_ = std::make_unique<StreamDriver>(address, HostOptions{}, kConnectTimeoutMs);
  } catch (const std::exception& e) {
    emit openFailed(QString::fromStdString(e.what()));
    return;
  }
  idle_->start();
  emit opened(QString::fromStdString(driver_->name()), driver_->hello());
}

void ControllerWorker::close() {
  if (!driver_) return;
  drop({});
}

void ControllerWorker::drop(const QString& why) {
  idle_->stop();
  driver_.reset();
  emit closed(why);
}

void ControllerWorker::drain() {
  if (!driver_) return;
  try {
    driver_->drain();  // STATUS and HEARTBEATs of no session: nothing to act on
  } catch (const LinkClosed& e) {
    drop(QString::fromStdString(e.what()));
  }
}

// --- The job and the stream ---

std::shared_ptr<const StreamJob> ControllerWorker::makeJob(const Scenario& scenario,
                                                           const StreamSettings& settings) {
  if (!driver_) {
    emit jobRefused(tr("not connected to a controller"));
    return nullptr;
  }
  try {
    // A mode the controller does not run is refused before the job (nothing is planned or sent).
    driver_->requireMode(settings.mode);
    return std::make_shared<const StreamJob>(makeStreamJob(scenario, settings, driver_->hello()));
  } catch (const std::exception& e) {
    emit jobRefused(withMethodNames(QString::fromStdString(e.what())));
    return nullptr;
  }
}

void ControllerWorker::prepare(const Scenario& scenario, const StreamSettings& settings) {
  if (const auto job = makeJob(scenario, settings)) emit jobReady(job, false);
}

void ControllerWorker::stream(const Scenario& scenario, const StreamSettings& settings) {
  const std::shared_ptr<const StreamJob> job = makeJob(scenario, settings);
  if (!job) return;
  emit jobReady(job, true);
  idle_->stop();

  // The session, its progress passed on at most every kProgressIntervalMs and once at the end.
  const std::int64_t start = hostClockMs();
  std::int64_t lastProgress = start - kProgressIntervalMs;
  StreamProgress last;
  const StreamReport report = driver_->stream(
      *job,
      [&](const StreamProgress& progress) {
        last = progress;
        const std::int64_t now = hostClockMs();
        if (now - lastProgress < kProgressIntervalMs) return;
        lastProgress = now;
        emit progressed(progress, now - start);
      },
      stopRequests_.get());
  emit progressed(last, hostClockMs() - start);
  emit finished(report);

  // The link may have gone with the session.
  idle_->start();
  drain();
}

}  // namespace trajlab
