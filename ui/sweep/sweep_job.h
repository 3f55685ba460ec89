#pragma once
// A sweep or an optimisation (core/tune) run in a worker thread on a copy of the scenario, with
// progress and Cancel (a CancelToken). Results come back in the GUI thread as signals; a newer
// start or Cancel drops whatever the one before still delivers.

#include <QObject>
#include <QString>
#include <QThreadPool>
#include <memory>
#include <string>

#include "common/cancel_token.h"
#include "scenario/scenario.h"
#include "tune/optimize.h"
#include "tune/sweep.h"

namespace trajlab {

class SweepJob : public QObject {
  Q_OBJECT
 public:
  explicit SweepJob(QObject* parent = nullptr);
  ~SweepJob() override;  // cancels the run under way and waits for it

  // Runs core's sweep() / optimize() on `base` (a value copy), `source` naming it in messages.
  void startSweep(const Scenario& base, const std::string& source, const SweepSpec& spec);
  void startOptimize(const Scenario& base, const std::string& source, const OptimizeSpec& spec);
  // Stops the run under way (emits cancelled()).
  void cancel();
  bool busy() const { return token_ != nullptr; }
  // Blocks until the worker is idle and its result delivered (tests).
  void waitForIdle();

 signals:
  void progress(double fraction);  // of the run under way, in [0, 1]
  void sweepDone(const trajlab::SweepResult& result);
  void optimizeDone(const trajlab::OptimizeResult& result);
  void failed(const QString& message);  // the core's message, in display units
  void cancelled();
  void busyChanged(bool busy);

 private:
  // Runs `work` in the worker; `deliver` then runs in the GUI thread unless overtaken.
  template <typename Work>
  void start(Work work);
  void finish();

  std::shared_ptr<CancelToken> token_;  // the run under way's token (null: idle)
  unsigned generation_ = 0;             // GUI thread only
  int pending_ = 0;                     // runs whose delivery has not yet come back
  QThreadPool pool_;
};

}  // namespace trajlab
