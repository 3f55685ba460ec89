#pragma once
// The link faults `trajlab-ctl-sim` injects, decided frame by frame from a seeded generator so
// that a run is repeatable: each frame either way is dropped with probability `drop`, else has
// one bit of its payload or CRC flipped with probability `corrupt` (the receiver's CRC check
// rejects it; the header is left alone so the frame's length stays what it was); frames are
// delivered `delayMs` late; the link is closed after `disconnectAfter` received frames; reading
// stops for `stallMs` once, after `stallAfter` received frames.

#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

namespace trajlab {

struct FaultSettings {
  double drop = 0;                      // probability a frame is lost, in [0, 1]
  double corrupt = 0;                   // probability a frame (not lost) is corrupted, [0, 1]
  int delayMs = 0;                      // every frame's extra latency [ms], ≥ 0
  std::optional<long> disconnectAfter;  // close the link after this many received frames
  std::optional<long>
      disconnectEveryMs;   // close the link each time this much wall time passed [ms]
  int stallMs = 0;         // stop reading this long once [ms], ≥ 0
  long stallAfter = 20;    // … after this many received frames
  std::uint64_t seed = 1;  // the generator's seed
};

class FaultInjector {
 public:
  explicit FaultInjector(const FaultSettings& settings);

  const FaultSettings& settings() const { return settings_; }

  enum class Fate { Deliver, Drop, Corrupt };
  // What happens to the next frame.
  Fate fate();
  // `frame` (a whole encoded frame) with one bit of its payload or CRC flipped.
  std::vector<std::uint8_t> corrupted(std::vector<std::uint8_t> frame);

  // Whether a --disconnect-every period ended by `now`; if so, the next one starts then.
  bool disconnectDue(std::chrono::steady_clock::time_point now);
  // A link came up at `now`: a period that ended while no link was up starts again, so that a
  // disconnect hits a host during its run, never as it connects.
  void linkStarted(std::chrono::steady_clock::time_point now);

  long drops() const { return dropped_; }          // frames dropped so far
  long corruptions() const { return corrupted_; }  // frames corrupted so far

 private:
  double uniform();  // in [0, 1)

  FaultSettings settings_;
  std::uint64_t state_;  // splitmix64
  long dropped_ = 0, corrupted_ = 0;
  std::chrono::steady_clock::time_point periodStart_ = std::chrono::steady_clock::now();
};

}  // namespace trajlab
