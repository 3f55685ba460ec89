#pragma once
// One axis of the emulated controller: a PCL-240K-like pulse generator fed a pulse count per timer
// period, with its own ramp limits, and the encoder counter its pulses drive. It executes an entry
// only within the axis limits (link/pulse_limits.h), and it brings the axis to rest from any rate
// with a deceleration no larger than the axis allows (a safe stop).

#include <cstdint>
#include <string>

#include "link/pulse_limits.h"

namespace trajlab {

class PulseGenerator {
 public:
  // An axis at encoder count `startPulses` [pulses] and at rest, with `limits` per period and a
  // safe-stop deceleration of `stopStep` [pulses/period²] (max_pulse_accel·dt², > 0).
  PulseGenerator(std::int64_t startPulses, PulseLimits limits, double stopStep);

  // "" when `pulses` may be emitted in the next period, otherwise why not (pulseLimitReason).
  std::string limitReason(std::int64_t pulses) const;

  // Emits `pulses` in this period (checked by the caller with limitReason).
  void emit(std::int64_t pulses);

  // One period of a safe stop: the rate falls towards 0 by at most the stop step, the pulses are
  // emitted with the fraction carried. True once the axis is at rest.
  bool decelerate();

  bool atRest() const { return rate_ == 0; }
  std::int64_t counter() const { return counter_; }  // encoder count [pulses]
  std::int64_t lastPulses() const { return last_; }  // pulses of the last period [pulses]

 private:
  PulseLimits limits_;
  double stopStep_;           // [pulses/period²]
  std::int64_t counter_ = 0;  // [pulses]
  std::int64_t last_ = 0;     // [pulses/period]
  double rate_ = 0;           // commanded rate [pulses/period]
  double carried_ = 0;        // fraction of a pulse not yet emitted in a stop [pulses]
};

}  // namespace trajlab
