#pragma once
// What the link targets stream: a short stretch of the paper example, so that an input costs its
// session and not the planning of a 3 s run. host_link makes the job on the HELLO it was given,
// record_seeds records real sessions of it (tests/fuzz/seeds/host_link, emulator_link).

#include <cstdint>

#include "host/stream_job.h"
#include "scenario/scenario.h"

namespace trajlab::fuzz {

// The paper example's robot, knots, timing and method on the first 100 mm of its line: a run of
// 0.55 s (553 ticks of 1 ms: TICKS frames of 254, 254 and 45, START after the second; 9 knots,
// one KNOTS frame).
inline Scenario linkScenario() {
  Scenario scenario = paperExample();
  scenario.name = "Paper Fig. 6, its first 100 mm";
  scenario.path.points = {Vec2(0.496, 0.276), Vec2(0.496, 0.176)};
  return scenario;
}

// The run a host_link input's first byte chooses: bit 0 knot mode, bit 1 Cartesian knots.
inline StreamSettings linkSettings(std::uint8_t flags) {
  StreamSettings settings;
  settings.mode = flags & 1 ? StreamMode::Knots : StreamMode::Ticks;
  settings.space = flags & 2 ? KnotSpace::Cartesian : KnotSpace::Joint;
  return settings;
}

}  // namespace trajlab::fuzz
