#pragma once
// A tick stream: what the axes are to do in each timer period, as pulses per axis — what tick
// mode sends, what knot mode's controller will execute, and what `stream --replay` reads back. A
// plain value: print it, check it, save it (io/tick_file.h).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "link/messages.h"
#include "plan/joint_knot.h"
#include "plan/planner_settings.h"

namespace trajlab {

struct Scenario;

struct TickStream {
  std::uint32_t timerPeriodUs = 0;                      // one period [µs]
  std::array<double, kAxes> pulsesPerRad{};             // [pulses/rad] per axis
  std::array<std::int64_t, kAxes> startPulses{};        // commanded count at the start [pulses]
  std::vector<std::array<std::int16_t, kAxes>> pulses;  // per period, per axis [pulses]

  // The commanded count after the last period [pulses]: start plus every period's pulses.
  std::array<std::int64_t, kAxes> endPulses() const;
  double duration() const { return pulses.size() * (timerPeriodUs * 1e-6); }  // [s]
  // The first `periods` periods (all of them when there are fewer): a run cut short.
  TickStream first(std::size_t periods) const;
  bool operator==(const TickStream&) const = default;
};

// The ticks of `scenario` planned with its own method (or `method`) and sampled at the
// controller's timer period (not the scenario's servo period; a deviation spec is resolved at the
// scenario's own, as everywhere): the on-line planner, the servo sampler and the grid ticker, as
// the controller's trajectory CPU runs them. Throws Error as
// streamPlan does, and "tick 12 of axis 1 (θ2): 40000 pulses do not fit a TICKS entry (±32767)".
TickStream planTicks(const Scenario& scenario, std::optional<Method> method,
                     std::uint32_t timerPeriodUs, std::array<double, kAxes> pulsesPerRad);

// What the controller's trajectory CPU makes of joint `knots` planned with `settings`: the same
// planner, sampler and ticker (emulator/trajectory_task.h), on its timer grid.
TickStream ticksOfKnots(const std::vector<JointKnot<double>>& knots,
                        const PlannerSettings& settings, std::uint32_t timerPeriodUs,
                        std::array<double, kAxes> pulsesPerRad);

// What an axis allows, from HELLO or CONFIG.
struct AxisLimit {
  std::uint32_t maxPulseRate = 0;   // [pulses/s]
  std::uint32_t maxPulseAccel = 0;  // [pulses/s²]
};

// Throws Error when a period of `ticks` is beyond an axis limit (link/pulse_limits.h), starting
// and ending at rest: "cannot stream: axis 2 (θ2) at t = 0.532 s (tick 532): 412 pulses in a
// period is beyond max_pulse_rate (at most 240 a period); that is 12.9 rad/s, the axis allows
// 7.54 rad/s".
void checkAxisLimits(const TickStream& ticks, const std::array<AxisLimit, kAxes>& limits);

}  // namespace trajlab
