#pragma once
// One computation at a time in a worker thread, with progress and Cancel (a CancelToken): the
// work runs on whatever it copied, its result comes back in the GUI thread, and a newer start or
// Cancel drops whatever the one before still delivers. The Sweep dock's sweeps and the
// comparison's knots-for-accuracy search run so.

#include <QObject>
#include <QString>
#include <QThreadPool>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "common/cancel_token.h"

namespace trajlab {

// A token whose progress reports run `onProgress(fraction)` in `context`'s thread (queued), for a
// worker that reports to the GUI thread.
std::shared_ptr<CancelToken> queuedProgressToken(QObject* context,
                                                 std::function<void(double)> onProgress);
// Blocks until `pending` (deliveries not yet back, counted in the GUI thread) is 0: waits for the
// pool's workers, then runs the deliveries they queued (tests, screenshots).
void drainWorkers(QThreadPool& pool, const int& pending);

class BackgroundJob : public QObject {
  Q_OBJECT
 public:
  // Runs in the worker with the run's token (check it, report the fraction done to it) and returns
  // what to do with the result in the GUI thread. An Error it throws becomes failed(message),
  // Cancelled becomes cancelled().
  using Work = std::function<std::function<void()>(const CancelToken* token)>;

  explicit BackgroundJob(QObject* parent = nullptr);
  ~BackgroundJob() override;  // cancels the run under way and waits for it

  // Starts `work`, cancelling the run under way.
  void start(Work work);
  // Stops the run under way (emits cancelled()); nothing when idle.
  void cancel();
  bool busy() const { return token_ != nullptr; }
  // Blocks until the worker is idle and its result delivered (tests); while results are held, until
  // the worker is idle and its result held.
  void waitForIdle();
  // Tests: while held, a result that comes back from the worker waits (busy() stays true) until
  // the hold ends, so that a test acts "while the run is under way" however fast the machine is.
  // A result overtaken or cancelled while held is dropped, as it is when it arrives late.
  void holdResults(bool hold);

 signals:
  void progress(double fraction);       // of the run under way, in [0, 1]
  void failed(const QString& message);  // the core's message, in display units
  void cancelled();
  void busyChanged(bool busy);

 private:
  void finish();
  void deliver(unsigned generation, const std::function<void()>& result);

  std::shared_ptr<CancelToken> token_;  // the run under way's token (null: idle)
  unsigned generation_ = 0;             // GUI thread only
  int pending_ = 0;                     // runs whose delivery has not yet come back
  bool held_ = false;                   // holdResults(true)
  std::vector<std::pair<unsigned, std::function<void()>>> heldResults_;  // by generation
  QThreadPool pool_;
};

}  // namespace trajlab
