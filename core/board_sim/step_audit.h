#pragma once
// The step and direction pins of the board's axes checked against the tick entries the host sent,
// with bounded memory (nothing is kept per step; entries only until the pins have passed them).
//
// The period grid. The board's timer periods are k·T after an unknown start t0, T the HELLO's
// timer period. The axis' n-th step since CONFIG belongs to the entry whose cumulative |pulses|
// passes n (the firmware executes entries in order), so a step of entry j at cycle c says
// t0 ∈ (c − (j+1)·T, c − j·T]. The grid is the intersection of these intervals over the run's
// steps: a step whose interval misses what the steps before it left is late (outside its period).
// A step whose DIR level disagrees with its entry's sign is a wrong-direction step.
//
// Matching ends where the board stops executing the host's entries: at an E-stop edge, at a
// STOP or ESTOP from the host, at a Stopping/Faulted STATUS from the board (the late steps of the
// ramp before it taken back), when an entry is missing or arrived after its period began (an
// underrun), or two periods after one link timeout from the last byte of a host that has left. The
// steps after that are the stop's: binned on the grid, their periods kept (to check the ramp),
// their time and distance measured.

#include <array>
#include <cstdint>
#include <deque>
#include <vector>

namespace trajlab {

inline constexpr std::size_t kBoardAxes = 2;

// What the audit found; the report's numbers.
struct StepTotals {
  std::array<std::int64_t, kBoardAxes> steps{};  // steps signed by DIR, since reset
  // The axes' counts: the last CONFIG's start_pulses and the steps since (steps before a CONFIG).
  std::array<std::int64_t, kBoardAxes> pulses{};
  std::array<std::int64_t, kBoardAxes> startPulses{};  // the last CONFIG's
  std::array<std::int64_t, kBoardAxes> matched{};  // start_pulses + the steps matched to entries
  std::uint64_t periods = 0;             // entries the pins executed (the last one matched)
  std::uint64_t lateSteps = 0;           // matched steps outside their period
  std::uint64_t wrongDirSteps = 0;       // matched steps with DIR against the entry's sign
  std::uint64_t extraSteps = 0;          // steps beyond the run's last entry
  std::uint64_t dirChangesInPulse = 0;   // DIR edges while STEP was high
  std::uint64_t minStepWidthCycles = 0;  // 0: no complete pulse
  std::uint64_t minDirSetupCycles = 0;   // DIR edge to the next STEP rise; 0: none measured
  std::array<std::uint64_t, kBoardAxes> minStepIntervalCycles{};  // 0: fewer than two steps
  std::array<std::int64_t, kBoardAxes> maxStepsInPeriod{};        // most |steps| in one grid period
  std::uint64_t runs = 0;                                         // CONFIGs seen
  // The stop (empty when the run ended by its last entry).
  bool stopped = false;
  const char* stopCause = "";      // "estop pin", "underrun", "host left", …
  std::uint64_t stopAtPeriod = 0;  // the grid period matching ended in
  std::array<std::int16_t, kBoardAxes>
      stopFromPulses{};                                 // the latest matched entry [pulses/period]
  std::array<std::int64_t, kBoardAxes> stopDistance{};  // signed steps after the stop began
  double stopDurationS = 0;  // from the stop's start to its last step [s]
  std::vector<std::array<std::int32_t, kBoardAxes>> stopPeriods;  // signed steps per grid period
  std::array<std::uint32_t, kBoardAxes> configDecel{};  // CONFIG's max_pulse_accel [pulses/s²]
  std::uint32_t linkTimeoutMs = 0;                      // CONFIG's
};

class StepAudit {
 public:
  // A board clocked at `cpuHz`; `maxStopPeriods`: stop periods kept at most.
  explicit StepAudit(std::uint32_t cpuHz, std::size_t maxStopPeriods = 100000)
      : cpuHz_(cpuHz), maxStopPeriods_(maxStopPeriods) {}

  // --- The link, as the bridge passed it ---
  void timerPeriod(std::uint64_t cycles) { periodCycles_ = cycles; }
  std::uint64_t periodCycles() const { return periodCycles_; }
  // CONFIG: a new run of `runLength` entries from the counts `startPulses`.
  void config(std::uint32_t runLength, std::array<std::int32_t, kBoardAxes> startPulses,
              std::array<std::uint32_t, kBoardAxes> decel, std::uint32_t linkTimeoutMs);
  // TICKS: entries `first` … of the run, accepted by the board at `cycle` (its ACK); an entry
  // seen again keeps its first time.
  void entries(std::uint32_t first, const std::vector<std::array<std::int16_t, kBoardAxes>>& pulses,
               std::uint64_t cycle);
  // The host's last byte so far was at `cycle`.
  void hostByte(std::uint64_t cycle) { lastHostByte_ = cycle; }
  // The host has left; the board's link timeout runs from its last byte.
  void hostLeft() { hostLeft_ = true; }
  // Matching ends at `cycle` for `cause` (STOP/ESTOP from the host, the E-stop pin); a stop the
  // board reports (`reported`) also clears the late steps of the `graceCycles` before it, which
  // were its ramp's.
  void stopAt(std::uint64_t cycle, const char* cause, bool reported = false,
              std::uint64_t graceCycles = 0);

  // --- The pins ---
  void step(std::size_t axis, bool level, std::uint64_t cycle);
  void dir(std::size_t axis, bool level, std::uint64_t cycle);

  // What was found so far.
  StepTotals totals() const;

 private:
  struct Entry {
    std::array<std::int16_t, kBoardAxes> pulses{};
    std::uint64_t acceptedAt = 0;
    bool present = false;
  };
  struct Axis {
    bool step = false, dir = false;
    std::uint64_t rise = 0, dirEdge = 0, lastRise = 0;
    bool haveRise = false, haveDirEdge = false;
    std::uint64_t entry = 0;  // the entry the next step belongs to
    std::uint32_t done = 0;   // its steps seen so far
  };
  void rise(std::size_t a, std::uint64_t cycle);
  void matchStep(std::size_t a, int sign, std::uint64_t cycle);
  void endMatching(std::uint64_t cycle, const char* cause);
  std::int64_t gridStart() const;                       // t0's estimate [cycles]
  std::uint64_t gridPeriod(std::uint64_t cycle) const;  // the grid period `cycle` is in
  void binStep(std::size_t a, int sign, std::uint64_t cycle);
  void dropPassedEntries(std::uint64_t cycle);
  const Entry* entryAt(std::uint64_t index) const;

  enum class Phase { Idle, Matching, Stopping };
  std::uint32_t cpuHz_;
  std::size_t maxStopPeriods_;
  Phase phase_ = Phase::Idle;
  std::uint64_t periodCycles_ = 0;
  std::array<Axis, kBoardAxes> axes_{};
  StepTotals totals_{};
  // The run.
  std::uint32_t runLength_ = 0;
  std::deque<Entry> entries_;  // entries entryBase_ … (absent ones not yet accepted)
  std::uint64_t entryBase_ = 0;
  std::deque<std::uint64_t> recentLate_;  // cycles of the latest late steps (a reported stop's)
  bool haveGrid_ = false;
  std::int64_t lo_ = 0, hi_ = 0;  // t0 ∈ [lo_, hi_] [cycles]
  std::uint64_t lastHostByte_ = 0;
  bool hostLeft_ = false;
  // The grid binning (every step, for the rates and the stop's periods).
  std::uint64_t binPeriod_ = 0;
  std::array<std::int64_t, kBoardAxes> binCount_{};
  std::uint64_t stopStartCycle_ = 0, lastStopStep_ = 0;
  std::uint64_t stopFirstPeriod_ = 0;
  std::array<std::int16_t, kBoardAxes> lastMatched_{};  // the latest entry a step matched
};

}  // namespace trajlab
