#include "host/tick_stream.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"
#include "eval/evaluate_piece.h"
#include "eval/knot_sampler.h"
#include "link/pulse_limits.h"
#include "link/pulse_quantizer.h"
#include "pipeline/knots_for_accuracy.h"
#include "pipeline/stream_plan.h"
#include "plan/planner_settings.h"

namespace trajlab {

namespace {

std::string axisName(std::size_t axis) {
  return "axis " + std::to_string(axis + 1) + " (θ" + std::to_string(axis + 1) + ")";
}

// Appends a period's pulses to `ticks`, refusing what a TICKS entry cannot hold.
void appendTick(TickStream& ticks, const std::array<std::int64_t, kAxes>& pulses) {
  std::array<std::int16_t, kAxes> entry{};
  for (std::size_t i = 0; i < kAxes; ++i) {
    if (std::llabs(pulses[i]) > std::numeric_limits<std::int16_t>::max())
      throw Error("tick " + std::to_string(ticks.pulses.size()) + " of " + axisName(i) + ": " +
                  std::to_string(pulses[i]) + " pulses do not fit a TICKS entry (±32767)");
    entry[i] = static_cast<std::int16_t>(pulses[i]);
  }
  ticks.pulses.push_back(entry);
}

}  // namespace

std::array<std::int64_t, kAxes> TickStream::endPulses() const {
  std::array<std::int64_t, kAxes> end = startPulses;
  for (const auto& period : pulses)
    for (std::size_t i = 0; i < kAxes; ++i) end[i] += period[i];
  return end;
}

TickStream TickStream::first(std::size_t periods) const {
  TickStream head = *this;
  head.pulses.resize(std::min(periods, pulses.size()));
  return head;
}

TickStream planTicks(const Scenario& scenario, std::optional<Method> method,
                     std::uint32_t timerPeriodUs, std::array<double, kAxes> pulsesPerRad) {
  // The plan on the controller's timer grid, on the knots the scenario's own servo period chose.
  Scenario onGrid = resolveKnots(scenario).scenario;
  onGrid.servoPeriod = timerPeriodUs * 1e-6;
  TickStream ticks{timerPeriodUs, pulsesPerRad, {}, {}};
  GridTicker ticker(pulsesPerRad);
  streamPlan(onGrid, method, "the controller", [&](const Sample& sample) {
    if (const auto pulses = ticker.add({sample.q[0], sample.q[1]})) appendTick(ticks, *pulses);
  });
  ticks.startPulses = *ticker.startCount();
  return ticks;
}

TickStream ticksOfKnots(const std::vector<JointKnot<double>>& knots,
                        const PlannerSettings& settings, std::uint32_t timerPeriodUs,
                        std::array<double, kAxes> pulsesPerRad) {
  TickStream ticks{timerPeriodUs, pulsesPerRad, {}, {}};
  KnotSampler sampler(settings, static_cast<int>(knots.size()) - 1, timerPeriodUs * 1e-6);
  GridTicker ticker(pulsesPerRad);
  const auto emit = [&](double t, const Piece<double>& piece) {
    const PieceValue<double> value = evaluatePiece<double, 0>(piece, t - piece.t0);
    if (const auto pulses = ticker.add({value.q[0], value.q[1]})) appendTick(ticks, *pulses);
  };
  for (const JointKnot<double>& knot : knots) sampler.push(knot, emit);
  sampler.finish(emit);
  ticks.startPulses = *ticker.startCount();
  return ticks;
}

void checkAxisLimits(const TickStream& ticks, const std::array<AxisLimit, kAxes>& limits) {
  const double dt = ticks.timerPeriodUs * 1e-6;
  for (std::size_t i = 0; i < kAxes; ++i) {
    const PulseLimits axis =
        pulseLimits(limits[i].maxPulseRate, limits[i].maxPulseAccel, ticks.timerPeriodUs);
    // From rest, every period, then to rest.
    std::int64_t previous = 0;
    for (std::size_t k = 0; k <= ticks.pulses.size(); ++k) {
      const std::int64_t pulses = k < ticks.pulses.size() ? ticks.pulses[k][i] : 0;
      // The words only for the tick that breaks a limit (a stream may hold 10⁷ ticks).
      if (!withinPulseLimits(previous, pulses, axis)) {
        const std::string reason = pulseLimitReason(previous, pulses, axis);
        const bool rate = std::llabs(pulses) > axis.maxPulses;
        const double ppr = ticks.pulsesPerRad[i];
        const std::string value = rate ? fmt(std::llabs(pulses) / dt / ppr) +
                                             " rad/s, the axis allows " +
                                             fmt(limits[i].maxPulseRate / ppr) + " rad/s"
                                       : fmt(std::llabs(pulses - previous) / (dt * dt) / ppr) +
                                             " rad/s^2, the axis allows " +
                                             fmt(limits[i].maxPulseAccel / ppr) + " rad/s^2";
        throw Error("cannot stream: " + axisName(i) + " at t = " + fmt(k * dt) + " s (tick " +
                    std::to_string(k) + (k == ticks.pulses.size() ? ", stopping at the end" : "") +
                    "): " + reason + "; that is " + value);
      }
      previous = pulses;
    }
  }
}

}  // namespace trajlab
