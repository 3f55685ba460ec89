#pragma once
// What the board is, as its HELLO announces it: the timer period, the tick buffer, and per axis
// the resolution and the limits the step generator sustains. Build options (CMake sets them):
//   TRAJLAB_BOARD_STEPS_PER_TURN  steps per turn of a joint: full steps · microsteps · gear
//                                 (default 200 · 16 · 5 = 16 000, 2546.48 pulses/rad)
//   TRAJLAB_BOARD_MAX_RATE        pulses/s per axis (default 50 000: measured in simavr, every
//                                 step lands in its period with both axes at it on the same
//                                 schedule and TICKS frames coming at the line's full 500 kbaud;
//                                 at most the step generator's 127 pulses a period)
//   TRAJLAB_BOARD_MAX_ACCEL       pulses/s² per axis (default 2 000 000: the motors' limit, and
//                                 the deceleration of a safe stop the host configures)

#include <stdint.h>

#include "board/board_pins.h"

#ifndef TRAJLAB_BOARD_STEPS_PER_TURN
#define TRAJLAB_BOARD_STEPS_PER_TURN 16000
#endif
#ifndef TRAJLAB_BOARD_MAX_RATE
#define TRAJLAB_BOARD_MAX_RATE 50000
#endif
#ifndef TRAJLAB_BOARD_MAX_ACCEL
#define TRAJLAB_BOARD_MAX_ACCEL 2000000
#endif

namespace trajlab {
namespace board {

constexpr uint8_t kAxes = 2;
constexpr uint16_t kProtocolVersion = 2;

// The timer period (one tick) and its length in CPU cycles: 16 000, within a 16-bit timer.
constexpr uint32_t kTimerPeriodUs = 1000;
constexpr uint16_t kPeriodCycles = static_cast<uint16_t>(kCpuHz / 1000000 * kTimerPeriodUs);
static_assert(kCpuHz / 1000000 * kTimerPeriodUs < 65536, "a period must fit the 16-bit timer");

// The tick buffer: 1024 entries of 4 bytes (half the RAM), a power of two for the ring's index.
constexpr uint16_t kBufferCapacity = 1024;

constexpr uint32_t kStepsPerTurn = TRAJLAB_BOARD_STEPS_PER_TURN;
constexpr uint32_t kMaxPulseRate = TRAJLAB_BOARD_MAX_RATE;
constexpr uint32_t kMaxPulseAccel = TRAJLAB_BOARD_MAX_ACCEL;

// The step generator's most steps in a period per axis (its Bresenham terms are bytes).
constexpr uint8_t kMaxStepsPerPeriod = 127;
static_assert(kMaxPulseRate >= 1 &&
                  (static_cast<uint64_t>(kMaxPulseRate) * kTimerPeriodUs + 999999) / 1000000 <=
                      kMaxStepsPerPeriod,
              "TRAJLAB_BOARD_MAX_RATE: at most 127 pulses a 1 ms period (127 000 pulses/s)");
static_assert(kMaxPulseAccel >= 1, "TRAJLAB_BOARD_MAX_ACCEL must be at least 1 pulse/s^2");
static_assert(kStepsPerTurn >= 7 && kStepsPerTurn <= 100000000,
              "TRAJLAB_BOARD_STEPS_PER_TURN: 7 to 10^8 (1 to 1.6e7 pulses/rad)");

// pulses_per_rad = steps per turn / 2π as the bits of an IEEE 754 binary64 (the AVR has no
// 64-bit double): from the fixed-point value steps · round(2^40 / 2π), exact to 6·10⁻¹².
constexpr uint64_t kTwoToThe40OverTwoPi = 174992710548ULL;
constexpr uint64_t f64BitsOfQ40(uint64_t q40) {
  int msb = 63;
  while (((q40 >> msb) & 1) == 0) --msb;
  const uint64_t mantissa = msb >= 52 ? q40 >> (msb - 52) : q40 << (52 - msb);
  const uint64_t exponent = static_cast<uint64_t>(msb - 40 + 1023);
  return (exponent << 52) | (mantissa & ((1ULL << 52) - 1));
}
constexpr uint64_t kPulsesPerRadBits = f64BitsOfQ40(kStepsPerTurn * kTwoToThe40OverTwoPi);

}  // namespace board
}  // namespace trajlab
