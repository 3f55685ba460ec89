#pragma once
// The step generator's schedule of one axis in one timer period (the paper's pulse generator,
// CPU #2's side): n steps spread evenly over a period of P cycles, step j at
//   t_j = floor((2j + 1) · P / (2n)),  j = 0 … n − 1,
// the middles of n equal slices, so every step is inside its period (t_0 ≥ P / 2n, the last
// before P − P / 2n) and consecutive steps are P / n apart to a cycle. The times follow from one
// another Bresenham's way (an interval, a fraction in 1/2n cycles and a carry), so the step
// interrupt adds and compares bytes and never divides; `planSteps` divides once a period.

#include <stdint.h>

namespace trajlab {
namespace board {

struct StepSchedule {
  uint16_t next = 0;      // the next step's time [cycles]: from the period start, or on the timer
  uint16_t interval = 0;  // P / n [cycles]
  uint8_t fraction = 0;   // the next time's fraction [1/(2n) cycles], < 2n
  uint8_t carryAt = 0;    // 2n − 2·(P mod n): a fraction at or above it carries a cycle
  uint8_t add = 0;        // 2·(P mod n) [1/(2n) cycles]
  uint8_t left = 0;       // steps still to come in this period
};

// The schedule of `steps` (0 … 127) in a period of `periodCycles`, times from the period start.
inline StepSchedule planSteps(uint8_t steps, uint16_t periodCycles) {
  StepSchedule s;
  s.left = steps;
  if (steps == 0) return s;
  const uint8_t twoN = static_cast<uint8_t>(2 * steps);
  s.interval = static_cast<uint16_t>(periodCycles / steps);
  s.add = static_cast<uint8_t>(2 * (periodCycles % steps));
  s.carryAt = static_cast<uint8_t>(twoN - s.add);
  s.next = static_cast<uint16_t>(periodCycles / twoN);
  s.fraction = static_cast<uint8_t>(periodCycles % twoN);
  return s;
}

// Moves `s` on to its next step's time (after a step was made); always inlined, since the step
// interrupt calls it and a call would make it save every register a callee may use.
inline __attribute__((always_inline)) void advanceStep(StepSchedule& s) {
  s.next = static_cast<uint16_t>(s.next + s.interval);
  if (s.fraction >= s.carryAt) {
    s.fraction = static_cast<uint8_t>(s.fraction - s.carryAt);
    s.next = static_cast<uint16_t>(s.next + 1);
  } else {
    s.fraction = static_cast<uint8_t>(s.fraction + s.add);
  }
}

}  // namespace board
}  // namespace trajlab
