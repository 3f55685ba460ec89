#include "emulator/pulse_generator.h"

#include <algorithm>
#include <cmath>

namespace trajlab {

PulseGenerator::PulseGenerator(std::int64_t startPulses, PulseLimits limits, double stopStep)
    : limits_(limits), stopStep_(stopStep), counter_(startPulses) {}

std::string PulseGenerator::limitReason(std::int64_t pulses) const {
  return pulseLimitReason(last_, pulses, limits_);
}

void PulseGenerator::emit(std::int64_t pulses) {
  counter_ += pulses;
  last_ = pulses;
  rate_ = static_cast<double>(pulses);
  carried_ = 0;
}

bool PulseGenerator::decelerate() {
  // The rate steps towards 0 by at most the stop step; the whole pulses of the step are emitted,
  // the fraction carried to the next period (so the ramp's pulses change by at most the step
  // plus one between periods).
  if (rate_ == 0) {
    last_ = 0;
    return true;
  }
  const double step = std::min(std::fabs(rate_), stopStep_);
  rate_ -= std::copysign(step, rate_);
  if (std::fabs(rate_) < 1e-12) rate_ = 0;
  carried_ += rate_;
  const auto pulses = static_cast<std::int64_t>(std::trunc(carried_));
  carried_ -= static_cast<double>(pulses);
  counter_ += pulses;
  last_ = pulses;
  return rate_ == 0;
}

}  // namespace trajlab
