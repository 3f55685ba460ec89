#pragma once
// The timer interrupt's side of the board (the paper's CPU #2): once a period it takes the next
// tick entry from the ring, checks it against the axis limits (spec "Axis limits") and hands the
// step generator the period's pulses; it starts a safe stop in the very period that finds a fault
// (an empty ring while running, an entry beyond a limit, the E-stop pin, a stop the main loop
// requested) and ramps each axis down at its max_pulse_accel, the fraction of a pulse carried.
// The main loop configures it and starts it only while it is at rest, requests stops at any time
// and reads its progress through `snapshot`; everything they share is volatile and read or
// written in atomic sections.

#include <stdint.h>

#include "board/board_limits.h"
#include "board/tick_ring.h"

namespace trajlab {
namespace board {

// Fault bits of STATUS.
constexpr uint16_t kFaultUnderrun = 0x0001;
constexpr uint16_t kFaultLinkLoss = 0x0002;
constexpr uint16_t kFaultEstop = 0x0004;
constexpr uint16_t kFaultAxisLimit = 0x0008;

// One axis as CONFIG sets it.
struct AxisSetup {
  int32_t startPulses = 0;     // the count the axis is at [pulses]
  uint32_t maxPulseRate = 0;   // [pulses/s]
  uint32_t maxPulseAccel = 0;  // [pulses/s²], ≥ 1: the safe stop's deceleration
};

// An amount of pulses, exact to 10⁻⁶ pulse: `whole` + `micro`·10⁻⁶, micro < 10⁶. The spec's
// safe-stop ramp is exact in units of 10⁻¹² pulse; with a timer period that is a whole number of
// milliseconds every one of its amounts is a whole number of micropulses (so bytes and u32s do,
// and the interrupt never divides).
struct Micropulses {
  uint16_t whole = 0;
  uint32_t micro = 0;
};
constexpr uint32_t kMicro = 1000000;
static_assert(kTimerPeriodUs % 1000 == 0, "the ramp's amounts are whole micropulses");

// The axis limits in pulses per period (spec "Axis limits"): |p_k| ≤ maxPulses,
// |p_k − p_{k−1}| ≤ maxChange; and the safe stop's fall of the rate a period.
struct AxisLimits {
  int16_t maxPulses = 0;  // ceil(max_pulse_rate · dt)
  int16_t maxChange = 0;  // ceil(max_pulse_accel · dt²) + 1
  Micropulses stopStep;   // max_pulse_accel · dt² [pulses/period²]
};
AxisLimits axisLimits(uint32_t maxPulseRate, uint32_t maxPulseAccel);

class Motion {
 public:
  enum Phase : uint8_t {
    kRest,      // no pulses: Configured, Stopped, Faulted or Idle
    kRunning,   // executing entries
    kStopping,  // ramping down
  };

  // What the main loop reads.
  struct Snapshot {
    Phase phase;
    bool faulted;           // at rest after a fault (else after the last entry or STOP)
    bool estopPressed;      // the E-stop input at the last period
    uint16_t faults;        // fault bits since configure or start
    uint32_t executed;      // entries executed since configure
    int32_t counts[kAxes];  // encoder counts [pulses]
  };

  TickRing& ring() { return ring_; }
  const TickRing& ring() const { return ring_; }

  // --- Main loop, only at rest ---
  // A new run of `runLength` entries from the axes' start counts: the ring emptied, the counters
  // and faults reset.
  void configure(const AxisSetup (&axes)[kAxes], uint32_t runLength);
  // Runs the entries buffered from the next period on; the faults are reset (a resumed run).
  void start();
  // Empties the ring (entries refused by a fault the main loop had not seen yet).
  void clearRing() { ring_.clear(); }

  // --- Main loop, any time ---
  // A safe stop from the next period: `fault` 0 (STOP: ends Stopped) or a fault bit (ends
  // Faulted). At rest, a fault bit is recorded and nothing moves.
  void requestStop(uint16_t fault);
  // Everything at once, in one atomic section (for STATUS; a long section delays the step
  // interrupts, so the main loop's every turn reads the bytes and `executed` alone).
  Snapshot snapshot() const;
  Phase phase() const { return phase_; }
  bool faulted() const { return faulted_; }
  bool estopPressed() const { return estopPressed_; }
  uint32_t executed() const;

  // --- Timer interrupt, once a period ---
  // The pulses per axis of the period that begins; `estopPressed` is the E-stop input.
  void period(bool estopPressed, int16_t (&pulses)[kAxes]);

 private:
  struct Axis {
    int32_t count = 0;      // encoder count [pulses]
    int16_t last = 0;       // pulses of the last period
    Micropulses rate;       // a stop's commanded rate, its magnitude [pulses/period]
    uint32_t carried = 0;   // a stop's fraction of a pulse not yet emitted [micropulses]
    bool negative = false;  // a stop's direction
    AxisLimits limits;
  };

  bool runEntry(int16_t (&pulses)[kAxes]);
  void beginStop(bool faulted);
  void ramp(int16_t (&pulses)[kAxes]);

  TickRing ring_;
  Axis axes_[kAxes];
  uint32_t runLength_ = 0;
  volatile uint32_t executed_ = 0;
  volatile Phase phase_ = kRest;
  volatile bool faulted_ = false;  // how the last stop ends / ended
  volatile bool estopPressed_ = false;
  volatile uint16_t faults_ = 0;
  volatile uint8_t stopRequest_ = 0;  // kStopNone, kStopEnd, kStopFault
};

}  // namespace board
}  // namespace trajlab
