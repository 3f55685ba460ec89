#pragma once
// The timer interrupt (the paper's CPU #2) and the step generator, one 16-bit timer per role, all
// at the CPU clock (16 MHz):
// - Timer4 counts periods (CTC, 16 000 cycles): its compare A interrupt at every period boundary
//   sets each axis's DIR and arms its step compare for the period that begins (prepared a period
//   ahead), counts the millisecond clock, then, interrupts enabled again, has Motion take the next
//   entry and plans its steps (planSteps) for the period after;
// - Timer1 (axis 0) and Timer3 (axis 1) run free (a wrap every 4.096 ms); their compare A
//   interrupts fire at each step: STEP high, the next step's time (advanceStep: adds and compares
//   of bytes), STEP low after the driver's pulse width.
// DIR changes only at a period boundary, at least half a step interval (and never less than the
// driver's setup time) before the period's first STEP edge.

#include <stdint.h>

namespace trajlab {
namespace board {
class Motion;
}
namespace firmware {

// Pins as outputs (STEP low, DIR low, drivers disabled), the E-stop input with its pull-up, and
// Timer1 running with the period interrupt; steps come from `motion`'s periods.
void stepTimerBegin(board::Motion& motion);
// Milliseconds since stepTimerBegin (the period count) [ms].
uint32_t milliseconds();
// Drivers on (ENABLE low) or off (high).
void enableDrivers(bool on);

}  // namespace firmware
}  // namespace trajlab
