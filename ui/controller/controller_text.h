#pragma once
// The controller's values as the Controller dock shows them: its state, its HELLO in its own units
// and in the arm's (rad/s, rad/s²), and the end of a stream in words. Text only: every value comes
// from core/host and core/link.

#include <QString>

#include "host/host_session.h"
#include "link/messages.h"
#include "metrics/rate_limits.h"

namespace trajlab {

// "Idle", "Configured", "Running", "Stopping", "Stopped", "Faulted".
QString stateText(ControllerState state);

// The HELLO as rich text: timer period [µs] and rate [kHz], buffer [entries] and what it holds
// of ticks [s], then per axis (one line for both when they are alike) the resolution
// [pulses/rad], the largest pulse rate [pulses/s] with the joint speed it allows [rad/s], and the
// largest ramp [pulses/s²] with the joint acceleration [rad/s²]; then, where the scenario sets
// velocity or acceleration limits (robot.limits, `scenarioLimits` in SI), those limits in the
// controller's pulses beside its own (core/link/rate_limits_in_pulses.h), marked where the
// scenario asks more than the controller allows.
QString helloText(const Hello& hello, const RateLimits& scenarioLimits = {});

// How a stream ended, in one or two lines: "ok: the controller ended at [a, b] pulses, as
// planned", or the report's error, then "faults: Underrun, LinkLoss" whenever the controller
// reported any (also after an ok end: faults are never dropped), then the totals (ticks, time,
// frames, resends, NAKs). `ticks` is the run's length [periods], `periodUs` one period [µs].
QString reportText(const StreamReport& report, std::size_t ticks, std::uint32_t periodUs);

}  // namespace trajlab
