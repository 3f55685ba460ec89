#pragma once
// The Controller dock's link thread: a worker object, moved to a QThread, that owns the link and
// does everything that blocks — opening it and asking for the HELLO, making the job
// (makeStreamJob) and streaming it, through the StreamDriver the CLI uses too
// (transport/stream_driver.h) — so the window never waits. Call its slots queued
// (QMetaObject::invokeMethod with the worker as context); it answers with queued signals. Between
// streams it drains what the controller sends and notices when the link closes.

#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <string>

#include "host/host_session.h"
#include "host/stream_job.h"
#include "link/messages.h"

class QTimer;

namespace trajlab {

struct Scenario;

class StreamDriver;

// How long a TCP connection may take to open [ms].
inline constexpr int kConnectTimeoutMs = 3000;
// Progress reaches the window at most this often [ms] (and once more at the end).
inline constexpr int kProgressIntervalMs = 100;

class ControllerWorker : public QObject {
  Q_OBJECT
 public:
  // `stopRequests` is read while streaming: 1 asks for STOP, 2 for ESTOP (host_loop.h).
  explicit ControllerWorker(std::shared_ptr<const std::atomic<int>> stopRequests,
                            QObject* parent = nullptr);
  // Closes the link.
  ~ControllerWorker() override;

  // Opens `address` and asks for the HELLO: `opened` or `openFailed`. A link already open is
  // closed first.
  void open(const std::string& address);
  // Closes the link: `closed("")`.
  void close();
  // Makes the job of `scenario` with `settings` for the connected controller without streaming
  // it: `jobReady(job, false)` or `jobRefused`.
  void prepare(const Scenario& scenario, const StreamSettings& settings);
  // Makes the job and streams it: `jobRefused` (nothing sent), or `jobReady(job, true)`, then
  // `progressed` at most every kProgressIntervalMs and once at the end, then `finished`.
  void stream(const Scenario& scenario, const StreamSettings& settings);

 signals:
  // The link is open and the controller said who it is (`address` as core writes it).
  void opened(const QString& address, const trajlab::Hello& hello);
  // Opening or the HELLO failed: core's message.
  void openFailed(const QString& error);
  // The link closed: "" when asked to, else why ("link tcp://… closed by the peer").
  void closed(const QString& why);
  // The job made for the scenario; `streaming`: it is being streamed now.
  void jobReady(std::shared_ptr<const trajlab::StreamJob> job, bool streaming);
  // makeStreamJob refused: its message, exactly; nothing was sent.
  void jobRefused(const QString& error);
  // The session's progress, `elapsedMs` [ms] after the stream began.
  void progressed(const trajlab::StreamProgress& progress, qint64 elapsedMs);
  // The session ended.
  void finished(const trajlab::StreamReport& report);

 private:
  std::shared_ptr<const StreamJob> makeJob(const Scenario& scenario,
                                           const StreamSettings& settings);
  // Reads what came between streams; a closed link ends it (`closed(why)`).
  void drain();
  void drop(const QString& why);

  std::shared_ptr<const std::atomic<int>> stopRequests_;
  std::unique_ptr<StreamDriver> driver_;  // the open link, or null
  QTimer* idle_;                          // drains the link between streams
};

}  // namespace trajlab
