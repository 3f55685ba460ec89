#pragma once
// A sweep or an optimisation (core/tune) run in a worker thread on a copy of the scenario, with
// progress and Cancel (shared/background_job.h). Results come back in the GUI thread as signals; a
// newer start or Cancel drops whatever the one before still delivers.

#include <string>

#include "shared/background_job.h"
#include "tune/optimize.h"
#include "tune/sweep.h"

namespace trajlab {

struct Scenario;

class SweepJob : public BackgroundJob {
  Q_OBJECT
 public:
  using BackgroundJob::BackgroundJob;

  // Runs core's sweep() / optimize() on `base` (a value copy), `source` naming it in messages.
  void startSweep(const Scenario& base, const std::string& source, const SweepSpec& spec);
  void startOptimize(const Scenario& base, const std::string& source, const OptimizeSpec& spec);

 signals:
  void sweepDone(const trajlab::SweepResult& result);
  void optimizeDone(const trajlab::OptimizeResult& result);
};

}  // namespace trajlab
