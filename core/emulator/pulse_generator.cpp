#include "emulator/pulse_generator.h"

#include <algorithm>

namespace trajlab {

PulseGenerator::PulseGenerator(std::int64_t startPulses, PulseLimits limits,
                               std::uint32_t maxPulseAccel, std::uint32_t periodUs)
    : limits_(limits),
      stopStep_(Fine{maxPulseAccel} * periodUs * periodUs),
      counter_(startPulses) {}

std::string PulseGenerator::limitReason(std::int64_t pulses) const {
  return pulseLimitReason(last_, pulses, limits_);
}

void PulseGenerator::emit(std::int64_t pulses) {
  counter_ += pulses;
  last_ = pulses;
  rate_ = Fine{pulses} * kPulse;
  carried_ = 0;
}

bool PulseGenerator::decelerate() {
  // The rate steps towards 0 by at most the stop step; the whole pulses of the carry are emitted
  // (integer division rounds toward zero), the fraction carried to the next period (so the
  // ramp's pulses change by at most the step plus one between periods).
  if (rate_ == 0) {
    last_ = 0;
    return true;
  }
  const Fine step = std::min(rate_ < 0 ? -rate_ : rate_, stopStep_);
  rate_ -= rate_ < 0 ? -step : step;
  carried_ += rate_;
  const auto pulses = static_cast<std::int64_t>(carried_ / kPulse);
  carried_ -= Fine{pulses} * kPulse;
  counter_ += pulses;
  last_ = pulses;
  return rate_ == 0;
}

}  // namespace trajlab
