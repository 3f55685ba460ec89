#pragma once
// What the host streams to a controller, decided before the first frame: the CONFIG, the entries
// (ticks or knots), what the controller will execute and the encoder counts it must end at. Made
// from a scenario and the controller's HELLO; refused (Error) when `validate` would refuse the
// scenario or the axes could not follow the plan, so nothing is ever sent that way.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "host/tick_stream.h"
#include "link/messages.h"
#include "plan/method_id.h"

namespace trajlab {

struct Scenario;

// How the user wants it streamed.
struct StreamSettings {
  StreamMode mode = StreamMode::Ticks;  // ticks or knots
  KnotSpace space = KnotSpace::Joint;   // knot mode: joint angles or Cartesian points
  std::optional<Method> method;         // the scenario's own when not given
  std::uint32_t linkTimeoutMs = 500;    // CONFIG's link timeout [ms]
};

struct StreamJob {
  Config config;            // the session's CONFIG
  std::vector<Knot> knots;  // knot mode: the run's knots as sent
  TickStream ticks;         // tick mode: the ticks sent; knot mode: what the controller executes

  // Entries of the run: ticks, or knots.
  std::size_t entries() const {
    return config.mode == StreamMode::Ticks ? ticks.pulses.size() : knots.size();
  }
  // The periods the first `entries` entries of the run settle: as many ticks, or in knot mode
  // those that end by the time of the last of these knots (all of them for the whole run).
  std::size_t ticksOf(std::size_t entries) const;
  // The encoder counts the controller must end at [pulses].
  std::array<std::int64_t, kAxes> expectedPulses() const { return ticks.endPulses(); }
};

// The job for `scenario` on the controller `hello` (a deviation spec resolved once, at the
// scenario's own method and servo period). Throws Error: the scenario's own problems (as
// validate), a method the controller cannot run ("global-spline is off-line: a controller
// cannot run it"), checkAxisLimits' refusals, and a plan HELLO's pulses_per_rad rounds to no
// pulse at all ("… every period of the plan rounds to 0 pulses on both axes …").
StreamJob makeStreamJob(const Scenario& scenario, const StreamSettings& settings,
                        const Hello& hello);

// Throws Error unless the controller of `hello` on the link `link` ("serial:/dev/pts/3@500000")
// runs `mode` (its HELLO's modes), naming it: `controller "mega2560-ramps" at
// serial:/dev/pts/3@500000 runs tick mode only (HELLO modes = ticks): stream with --mode ticks`.
void requireStreamMode(const Hello& hello, StreamMode mode, const std::string& link);

// A job that sends `ticks` again as they are (stream --replay): their timer period and
// resolution must be the controller's. Throws Error naming the mismatch, and checkAxisLimits'.
StreamJob replayJob(const TickStream& ticks, const Hello& hello, std::uint32_t linkTimeoutMs);

}  // namespace trajlab
