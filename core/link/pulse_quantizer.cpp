#include "link/pulse_quantizer.h"

#include <cmath>
#include <string>

#include "common/error.h"

namespace trajlab {

namespace {

constexpr double kMostPulses = 9e15;  // below 2^53: every count is exact in a double

std::string axisName(const char* name, std::size_t axis) {
  return "pulse quantizer: " + std::string(name) + "[" + std::to_string(axis) + "] = ";
}

}  // namespace

PulseQuantizer::PulseQuantizer(std::array<double, kAxes> pulsesPerRad,
                               std::array<double, kAxes> qStart)
    : pulsesPerRad_(pulsesPerRad) {
  for (std::size_t i = 0; i < kAxes; ++i) {
    if (!(pulsesPerRad[i] > 0) || !std::isfinite(pulsesPerRad[i]))
      throw Error(axisName("pulses_per_rad", i) + fmt(pulsesPerRad[i]) +
                  ", must be > 0 and finite");
    count_[i] = quantize(qStart[i], i);
  }
}

std::int64_t PulseQuantizer::quantize(double q, std::size_t axis) const {
  if (!std::isfinite(q)) throw Error(axisName("q", axis) + fmt(q) + " rad is not finite");
  const double pulses = q * pulsesPerRad_[axis];
  if (!(std::fabs(pulses) <= kMostPulses))
    throw Error(axisName("q", axis) + fmt(q) + " rad is beyond ±9e15 pulses");
  return std::llround(pulses);
}

std::array<std::int64_t, kAxes> PulseQuantizer::step(std::array<double, kAxes> q) {
  std::array<std::int64_t, kAxes> pulses{};
  for (std::size_t i = 0; i < kAxes; ++i) {
    const std::int64_t target = quantize(q[i], i);
    pulses[i] = target - count_[i];
    count_[i] = target;
  }
  return pulses;
}

GridTicker::GridTicker(std::array<double, kAxes> pulsesPerRad) : pulsesPerRad_(pulsesPerRad) {
  PulseQuantizer(pulsesPerRad, {0, 0});  // the check, before the first position
}

std::optional<std::array<std::int64_t, kAxes>> GridTicker::add(std::array<double, kAxes> q) {
  if (quantizer_) return quantizer_->step(q);
  quantizer_.emplace(pulsesPerRad_, q);
  start_ = quantizer_->count();
  return std::nullopt;
}

}  // namespace trajlab
