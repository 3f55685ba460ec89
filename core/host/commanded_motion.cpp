#include "host/commanded_motion.h"

#include "common/error.h"
#include "metrics/compute_metrics.h"
#include "pipeline/prepared_scenario.h"

namespace trajlab {

std::vector<Sample> commandedSamples(const PreparedScenario& prepared, const TickStream& ticks) {
  const Reference& reference = prepared.reference;
  const double dt = ticks.timerPeriodUs * 1e-6;
  const std::size_t n = ticks.pulses.size() + 1;
  std::vector<Sample> samples(n);
  // Positions and times: the period boundaries.
  std::array<std::int64_t, kAxes> count = ticks.startPulses;
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0)
      for (std::size_t i = 0; i < kAxes; ++i) count[i] += ticks.pulses[k - 1][i];
    Sample& s = samples[k];
    const std::size_t last = reference.t.size() - 1;
    s.t = k <= last ? reference.t[k] : reference.t[last] + static_cast<double>(k - last) * dt;
    s.desired = reference.point[std::min(k, last)];
    s.q = {count[0] / ticks.pulsesPerRad[0], count[1] / ticks.pulsesPerRad[1]};
    s.tool = prepared.robot.forward(s.q);
  }
  // Rates over the next period, and their change.
  for (std::size_t k = 0; k + 1 < n; ++k)
    samples[k].dq = (samples[k + 1].q - samples[k].q) / (samples[k + 1].t - samples[k].t);
  for (std::size_t k = 1; k < n; ++k) samples[k].ddq = (samples[k].dq - samples[k - 1].dq) / dt;
  return samples;
}

PlanResult commandedPlan(const PreparedScenario& prepared, const TickStream& ticks) {
  PlanResult plan;
  plan.settings = prepared.scenario.planner;
  plan.samples = commandedSamples(prepared, ticks);
  plan.metrics = sampledMotionMetrics(prepared.desired(), plan.samples);
  return plan;
}

}  // namespace trajlab
