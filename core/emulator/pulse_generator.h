#pragma once
// One axis of the emulated controller: a PCL-240K-like pulse generator fed a pulse count per timer
// period, with its own ramp limits, and the encoder counter its pulses drive. It executes an entry
// only within the axis limits (link/pulse_limits.h), and it brings the axis to rest from any rate
// with a deceleration no larger than the axis allows (a safe stop), in the spec's exact integer
// arithmetic (START, STOP, ESTOP: "The ramp, per axis").

#include <cstdint>
#include <string>

#include "link/pulse_limits.h"

namespace trajlab {

class PulseGenerator {
 public:
  // An axis at encoder count `startPulses` [pulses] and at rest, with `limits` per period and a
  // safe-stop deceleration of `maxPulseAccel` [pulses/s², ≥ 1] under a timer period of
  // `periodUs` [µs].
  PulseGenerator(std::int64_t startPulses, PulseLimits limits, std::uint32_t maxPulseAccel,
                 std::uint32_t periodUs);

  // "" when `pulses` may be emitted in the next period, otherwise why not (pulseLimitReason).
  std::string limitReason(std::int64_t pulses) const;

  // Emits `pulses` in this period (checked by the caller with limitReason).
  void emit(std::int64_t pulses);

  // One period of a safe stop: the rate falls towards 0 by at most the stop step, the whole
  // pulses are emitted (rounded toward zero) and the fraction carried. True once the axis is at
  // rest.
  bool decelerate();

  bool atRest() const { return rate_ == 0; }
  std::int64_t counter() const { return counter_; }  // encoder count [pulses]
  std::int64_t lastPulses() const { return last_; }  // pulses of the last period [pulses]

 private:
  // The ramp's quantities in units of 10⁻¹² pulse, so that a step of max_pulse_accel·T² (T the
  // period [µs]) is exact: up to 4.3·10⁹ pulses/s² · 10¹² µs², beyond 64 bits.
  __extension__ using Fine = __int128;
  static constexpr Fine kPulse = 1'000'000'000'000;  // one pulse [10⁻¹² pulse]

  PulseLimits limits_;
  Fine stopStep_;             // the rate's fall per period [10⁻¹² pulse/period]
  std::int64_t counter_ = 0;  // [pulses]
  std::int64_t last_ = 0;     // [pulses/period]
  Fine rate_ = 0;             // commanded rate [10⁻¹² pulse/period]
  Fine carried_ = 0;          // fraction of a pulse not yet emitted in a stop [10⁻¹² pulse]
};

}  // namespace trajlab
