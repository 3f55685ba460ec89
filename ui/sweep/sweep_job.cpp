#include "sweep/sweep_job.h"
#include "scenario/scenario.h"

#include <memory>

namespace trajlab {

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

}  // namespace trajlab
