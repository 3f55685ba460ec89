#include "controller/controller_worker.h"

#include <QTimer>

#include "common/error.h"
#include "host/host_loop.h"
#include "link/byte_link.h"
#include "transport/link_open.h"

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

ControllerWorker::~ControllerWorker() {
  frames_.reset();
  if (link_) link_->close();
}

// --- The link ---

void ControllerWorker::open(const std::string& address) {
  if (link_) close();
  try {
    std::unique_ptr<ByteLink> link = openLink(address, kConnectTimeoutMs);
    auto frames = std::make_unique<FrameLink>(*link);
    hello_ = requestHello(*frames);
    link_ = std::move(link);
    frames_ = std::move(frames);
  } catch (const std::exception& e) {
    emit openFailed(QString::fromStdString(e.what()));
    return;
  }
  idle_->start();
  emit opened(QString::fromStdString(link_->name()), hello_);
}

void ControllerWorker::close() {
  if (!link_) return;
  drop({});
}

void ControllerWorker::drop(const QString& why) {
  idle_->stop();
  frames_.reset();
  link_->close();
  link_.reset();
  emit closed(why);
}

void ControllerWorker::drain() {
  if (!frames_) return;
  try {
    frames_->receive(0);  // STATUS and HEARTBEATs of no session: nothing to act on
  } catch (const LinkClosed& e) {
    drop(QString::fromStdString(e.what()));
  }
}

// --- The job and the stream ---

std::shared_ptr<const StreamJob> ControllerWorker::makeJob(const Scenario& scenario,
                                                           const StreamSettings& settings) {
  if (!frames_) {
    emit jobRefused(tr("not connected to a controller"));
    return nullptr;
  }
  try {
    return std::make_shared<const StreamJob>(makeStreamJob(scenario, settings, hello_));
  } catch (const std::exception& e) {
    emit jobRefused(QString::fromStdString(e.what()));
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

  // The session, its progress passed on at most every kProgressIntervalMs.
  const std::int64_t start = hostClockMs();
  std::int64_t lastProgress = start - kProgressIntervalMs;
  HostSession session(*job, hello_, HostOptions{}, start);
  StreamReport report;
  try {
    report = runSession(
        *frames_, session,
        [&](const StreamProgress& progress) {
          const std::int64_t now = hostClockMs();
          if (now - lastProgress < kProgressIntervalMs) return;
          lastProgress = now;
          emit progressed(progress, now - start);
        },
        stopRequests_.get());
  } catch (const std::exception& e) {  // not the link's closing (the session reports that)
    report = session.report();
    report.ok = false;
    report.error = e.what();
  }
  emit progressed(session.progress(), hostClockMs() - start);
  emit finished(report);

  // The link may have gone with the session.
  idle_->start();
  drain();
}

}  // namespace trajlab
