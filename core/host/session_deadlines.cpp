#include "host/session_deadlines.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "link/frame.h"

namespace trajlab {

namespace {

// A deadline [ms] as a whole number of milliseconds, rounded up and kept finite (a ramp at
// 1 pulse/s² may take years; beyond ~30 000 years the deadline stays there).
std::int64_t wholeMs(double ms) {
  return static_cast<std::int64_t>(std::ceil(std::min(ms, 1e15)));
}

}  // namespace

std::int64_t SessionDeadlines::finishMs(std::uint64_t remainingTicks) const {
  return wholeMs(floorMs + 2.0 * static_cast<double>(remainingTicks) * periodMs);
}

SessionDeadlines sessionDeadlines(const StreamJob& job, const Hello& hello,
                                  const HostOptions& options) {
  SessionDeadlines d;
  d.floorMs = options.deadlineFloorMs;
  d.periodMs = hello.timerPeriodUs * 1e-3;
  // Every resend of a frame waited for, and a window of the largest frames on a slow link.
  const double resendBudgetMs =
      static_cast<double>(options.ackTimeoutMs) * (options.maxResends + 1);
  const double windowMs = options.linkBytesPerS > 0
                              ? 1000.0 * options.window * kMaxFrameSize / options.linkBytesPerS
                              : 0;
  d.linkMs = wholeMs(d.floorMs + resendBudgetMs + windowMs);
  d.runMs = wholeMs(d.floorMs + job.config.linkTimeoutMs + 2 * (kStatusPeriodMs + d.periodMs));
  // The longest ramp down [ms]: from the run's fastest period (one pulse more for the rounding)
  // at the axis's max_pulse_accel.
  double rampMs = 0;
  for (std::size_t i = 0; i < kAxes; ++i) {
    int fastest = 0;
    for (const auto& period : job.ticks.pulses) fastest = std::max(fastest, std::abs(period[i]));
    const double rate = (fastest + 1) / (d.periodMs * 1e-3);  // [pulses/s]
    rampMs = std::max(rampMs, 1000.0 * rate / hello.axes[i].maxPulseAccel);
  }
  d.stopMs = wholeMs(d.floorMs + resendBudgetMs + rampMs);
  return d;
}

}  // namespace trajlab
