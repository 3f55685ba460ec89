#pragma once
// The link faults `trajlab-ctl-sim` injects. Whether a frame is dropped or corrupted is a pure
// function of the seed, its direction, its bytes and how many times the same bytes passed that
// way on this link before (so a resend gets a fate of its own): the same seed and the same frames
// give the same faults, whatever the timing interleaves, and a failing run can be replayed. Each
// frame either way is dropped with probability `drop`, else has one bit of its payload or CRC
// flipped with probability `corrupt` (the receiver's CRC check rejects it; the header is left
// alone so the frame's length stays what it was); frames are delivered `delayMs` late; the link
// is closed after `disconnectAfter` received frames; reading stops for `stallMs` once, after
// `stallAfter` received frames.

#include <chrono>
#include <cstdint>
#include <optional>
#include <unordered_map>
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
  std::uint64_t seed = 1;  // the seed every fate is drawn from
};

// Which way a frame travels.
enum class FrameDirection { ToController, ToHost };

class FaultInjector {
 public:
  explicit FaultInjector(const FaultSettings& settings);

  const FaultSettings& settings() const { return settings_; }

  // What reaches the other side of `frame` (a whole encoded frame) travelling `direction`:
  // nothing (dropped), or its bytes, one bit of its payload or CRC flipped when corrupted.
  std::optional<std::vector<std::uint8_t>> pass(FrameDirection direction,
                                                std::vector<std::uint8_t> frame);

  // Whether a --disconnect-every period ended by `now`; if so, the next one starts then.
  bool disconnectDue(std::chrono::steady_clock::time_point now);
  // A link came up at `now`: the frames it carries are counted afresh, and a period that ended
  // while no link was up starts again, so that a disconnect hits a host during its run, never
  // as it connects.
  void linkStarted(std::chrono::steady_clock::time_point now);

  long drops() const { return dropped_; }          // frames dropped so far
  long corruptions() const { return corrupted_; }  // frames corrupted so far

 private:
  // The times each frame's bytes passed one way on this link, by their hash; forgotten when it
  // holds kRemembered of them (a resend follows its frame within a few dozen frames).
  static constexpr std::size_t kRemembered = 4096;
  using Seen = std::unordered_map<std::uint64_t, std::uint32_t>;

  FaultSettings settings_;
  Seen seen_[2];  // per FrameDirection
  long dropped_ = 0, corrupted_ = 0;
  std::chrono::steady_clock::time_point periodStart_ = std::chrono::steady_clock::now();
};

}  // namespace trajlab
