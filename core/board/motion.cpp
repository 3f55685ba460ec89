#include "board/motion.h"

namespace trajlab {
namespace board {

namespace {

// The main loop's stop requests.
constexpr uint8_t kStopNone = 0;
constexpr uint8_t kStopEnd = 1;    // STOP: ends Stopped
constexpr uint8_t kStopFault = 2;  // a fault: ends Faulted

int16_t magnitude(int16_t value) {
  return value < 0 ? static_cast<int16_t>(-value) : value;
}

int16_t clampToI16(uint64_t value) {
  return value > 32767 ? static_cast<int16_t>(32767) : static_cast<int16_t>(value);
}

}  // namespace

AxisLimits axisLimits(uint32_t maxPulseRate, uint32_t maxPulseAccel) {
  // In integers: dt = kTimerPeriodUs µs, so rate·dt = rate·periodUs / 10^6 and
  // accel·dt² = accel·periodUs² / 10^12 pulses, accel·periodUs² / 10^6 micropulses.
  const uint64_t periodUs = kTimerPeriodUs;
  const uint64_t rateUs = static_cast<uint64_t>(maxPulseRate) * periodUs;
  const uint64_t accelUs2 = static_cast<uint64_t>(maxPulseAccel) * periodUs * periodUs;
  AxisLimits limits;
  limits.maxPulses = clampToI16((rateUs + 999999) / 1000000);
  limits.maxChange = clampToI16((accelUs2 + 999999999999ULL) / 1000000000000ULL + 1);
  const uint64_t stepMicro = accelUs2 / kMicro;
  limits.stopStep.whole = static_cast<uint16_t>(clampToI16(stepMicro / kMicro));
  limits.stopStep.micro = static_cast<uint32_t>(stepMicro % kMicro);
  return limits;
}

// --- Main loop ---

void Motion::configure(const AxisSetup (&axes)[kAxes], uint32_t runLength) {
  AtomicSection atomic;
  ring_.clear();
  for (uint8_t i = 0; i < kAxes; ++i) {
    Axis& axis = axes_[i];
    axis.count = axes[i].startPulses;
    axis.last = 0;
    axis.rate = Micropulses();
    axis.carried = 0;
    axis.limits = axisLimits(axes[i].maxPulseRate, axes[i].maxPulseAccel);
  }
  runLength_ = runLength;
  executed_ = 0;
  faults_ = 0;
  faulted_ = false;
  stopRequest_ = kStopNone;
  phase_ = kRest;
}

void Motion::start() {
  AtomicSection atomic;
  faults_ = 0;
  faulted_ = false;
  stopRequest_ = kStopNone;
  phase_ = kRunning;
}

void Motion::requestStop(uint16_t fault) {
  AtomicSection atomic;
  faults_ = static_cast<uint16_t>(faults_ | fault);
  if (phase_ == kRest) return;
  // A fault outranks a STOP: the stop then ends Faulted.
  if (fault != 0 || stopRequest_ == kStopNone) stopRequest_ = fault != 0 ? kStopFault : kStopEnd;
}

Motion::Snapshot Motion::snapshot() const {
  AtomicSection atomic;
  Snapshot s;
  s.phase = phase_;
  s.faulted = faulted_;
  s.estopPressed = estopPressed_;
  s.faults = faults_;
  s.executed = executed_;
  for (uint8_t i = 0; i < kAxes; ++i) s.counts[i] = axes_[i].count;
  return s;
}

uint32_t Motion::executed() const {
  AtomicSection atomic;
  return executed_;
}

// --- Timer interrupt ---

void Motion::period(bool estopPressed, int16_t (&pulses)[kAxes]) {
  estopPressed_ = estopPressed;
  pulses[0] = pulses[1] = 0;
  if (phase_ == kRunning) {
    // The period that finds a stop's cause is the first of its ramp.
    if (estopPressed) {
      faults_ = static_cast<uint16_t>(faults_ | kFaultEstop);
      beginStop(true);
    } else if (stopRequest_ != kStopNone) {
      beginStop(stopRequest_ == kStopFault);
    } else if (runEntry(pulses)) {
      return;
    }
  } else if (phase_ == kStopping) {
    // A fault during a STOP's ramp (the E-stop input, a requested one): the same ramp, ending
    // Faulted.
    if (estopPressed) faults_ = static_cast<uint16_t>(faults_ | kFaultEstop);
    if (estopPressed || stopRequest_ == kStopFault) faulted_ = true;
    stopRequest_ = kStopNone;
  }
  if (phase_ == kStopping) ramp(pulses);
}

bool Motion::runEntry(int16_t (&pulses)[kAxes]) {
  const TickEntry* entry = ring_.front();
  if (entry == nullptr) {
    faults_ = static_cast<uint16_t>(faults_ | kFaultUnderrun);
    beginStop(true);
    return false;
  }
  // An entry beyond an axis limit is not executed.
  for (uint8_t i = 0; i < kAxes; ++i) {
    const Axis& axis = axes_[i];
    const int16_t p = entry->pulses[i];
    if (magnitude(p) > axis.limits.maxPulses ||
        magnitude(static_cast<int16_t>(p - axis.last)) > axis.limits.maxChange) {
      faults_ = static_cast<uint16_t>(faults_ | kFaultAxisLimit);
      beginStop(true);
      return false;
    }
  }
  for (uint8_t i = 0; i < kAxes; ++i) {
    Axis& axis = axes_[i];
    pulses[i] = axis.last = entry->pulses[i];
    axis.count += pulses[i];
  }
  ring_.pop();
  executed_ = executed_ + 1;
  if (executed_ != runLength_) return true;
  // The last entry: the run ends at rest, its last period within the change limit of none.
  for (uint8_t i = 0; i < kAxes; ++i)
    if (magnitude(axes_[i].last) > axes_[i].limits.maxChange) {
      faults_ = static_cast<uint16_t>(faults_ | kFaultAxisLimit);
      beginStop(true);
      return true;
    }
  for (Axis& axis : axes_) axis.last = 0;
  faulted_ = false;
  phase_ = kRest;
  return true;
}

void Motion::beginStop(bool faulted) {
  ring_.discard();
  stopRequest_ = kStopNone;
  faulted_ = faulted;
  for (Axis& axis : axes_) {
    axis.negative = axis.last < 0;
    axis.rate.whole = static_cast<uint16_t>(magnitude(axis.last));
    axis.rate.micro = 0;
    axis.carried = 0;
  }
  phase_ = kStopping;
}

void Motion::ramp(int16_t (&pulses)[kAxes]) {
  // The spec's ramp, on magnitudes (a ramp keeps its sign): R ← R − min(R, S); C ← C + R; the
  // period emits the whole pulses of C, keeping its fraction. The axis is at rest in the period R
  // reaches 0 (emitting 0: C < 1), an axis at rest emits 0.
  ring_.discard();
  bool rest = true;
  for (uint8_t i = 0; i < kAxes; ++i) {
    Axis& axis = axes_[i];
    Micropulses& rate = axis.rate;
    if (rate.whole == 0 && rate.micro == 0) {
      pulses[i] = axis.last = 0;
      continue;
    }
    const Micropulses& step = axis.limits.stopStep;
    if (rate.whole < step.whole || (rate.whole == step.whole && rate.micro <= step.micro)) {
      rate = Micropulses();
    } else if (rate.micro >= step.micro) {
      rate.whole = static_cast<uint16_t>(rate.whole - step.whole);
      rate.micro -= step.micro;
    } else {
      rate.whole = static_cast<uint16_t>(rate.whole - step.whole - 1);
      rate.micro = rate.micro + kMicro - step.micro;
    }
    uint16_t whole = rate.whole;
    axis.carried += rate.micro;
    if (axis.carried >= kMicro) {
      axis.carried -= kMicro;
      ++whole;
    }
    const int16_t emitted =
        axis.negative ? static_cast<int16_t>(-whole) : static_cast<int16_t>(whole);
    pulses[i] = axis.last = emitted;
    axis.count += emitted;
    if (rate.whole != 0 || rate.micro != 0) rest = false;
  }
  if (rest) phase_ = kRest;
}

}  // namespace board
}  // namespace trajlab
