#include "step_timer.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <stddef.h>

#include "board/board_limits.h"
#include "board/board_pins.h"
#include "board/motion.h"
#include "board/step_schedule.h"

namespace trajlab {
namespace firmware {

namespace {

using board::StepSchedule;

// The pins of board_pins.h as the registers they are in (checked against it below).
constexpr uint8_t kStep0 = _BV(PF0);
constexpr uint8_t kDir0 = _BV(PF1);
constexpr uint8_t kStep1 = _BV(PF6);
constexpr uint8_t kDir1 = _BV(PF7);
constexpr uint8_t kEnable1 = _BV(PF2);  // PORTF
constexpr uint8_t kEnable0 = _BV(PD7);  // PORTD
constexpr uint8_t kEstop = _BV(PE5);    // PINE
static_assert(board::kAxis0Step.port == 'F' && board::kAxis0Step.bit == 0 &&
                  board::kAxis0Dir.port == 'F' && board::kAxis0Dir.bit == 1 &&
                  board::kAxis1Step.port == 'F' && board::kAxis1Step.bit == 6 &&
                  board::kAxis1Dir.port == 'F' && board::kAxis1Dir.bit == 7 &&
                  board::kAxis0Enable.port == 'D' && board::kAxis0Enable.bit == 7 &&
                  board::kAxis1Enable.port == 'F' && board::kAxis1Enable.bit == 2 &&
                  board::kEstop.port == 'E' && board::kEstop.bit == 5,
              "the registers below are board_pins.h's pins");
static_assert(board::kStepIdleLevel == 0 && board::kDirPositiveLevel == 1 &&
                  board::kEnableOnLevel == 0 && board::kEstopRunLevel == 0,
              "the levels below are board_pins.h's");

// A compare set closer than this to its timer would be missed: it is moved to this far ahead.
// Also the least time from a DIR change to the STEP edge it precedes.
constexpr int16_t kLateMargin =
    board::kDirSetupMinCycles + 8 > 24 ? board::kDirSetupMinCycles + 8 : 24;

// What the period interrupt prepared for the next period, and the steps under way: their times
// (on the axis's timer) in steps0/steps1, their count left in GPIOR0/GPIOR1 (I/O registers: the
// step interrupt counts down with in/dec/out).
struct AxisPlan {
  bool negative;          // DIR low
  StepSchedule schedule;  // times from the period start
};
AxisPlan nextPlan[board::kAxes];
StepSchedule steps0;  // axis 0's steps of this period (Timer1)
StepSchedule steps1;  // axis 1's (Timer3)
volatile uint32_t msClock = 0;
volatile bool planning = false;  // the period interrupt is making the next period's plan
volatile uint16_t overruns = 0;  // periods that found the plan not ready (for a debugger)
board::Motion* motionOf = nullptr;

// Steps still due when a period ends (the CPU overloaded) are made at once, so none is lost.
inline __attribute__((always_inline)) void flushSteps(volatile uint8_t& left, uint8_t stepBit) {
  while (left > 0) {
    PORTF |= stepBit;
    __builtin_avr_delay_cycles(board::kStepWidthMinCycles);
    PORTF &= static_cast<uint8_t>(~stepBit);
    __builtin_avr_delay_cycles(board::kStepWidthMinCycles);
    left = static_cast<uint8_t>(left - 1);
  }
}

// One axis's step timer: its counter, compare, mask and flag registers.
struct StepTimer {
  volatile uint16_t& count;
  volatile uint16_t& compare;
  volatile uint8_t& mask;
  volatile uint8_t& flags;
};

// The least compare value: simavr 1.6 misses a compare at 0 … 3, just after its timer wraps
// (its overflow event runs a few cycles late and skips compares already "past"); a compare below
// 8 is moved to 8, a step 0.5 µs late at most (on the board it only costs that).
constexpr uint8_t kLeastCompare = 8;

// The compare at `when`, or kLateMargin ahead of the timer when `when` is (nearly) past; never
// below kLeastCompare.
inline __attribute__((always_inline)) uint16_t compareTime(volatile uint16_t& count,
                                                           uint16_t when) {
  const uint16_t now = count;
  const uint16_t at = static_cast<int16_t>(when - now) < kLateMargin
                          ? static_cast<uint16_t>(now + kLateMargin)
                          : when;
  return at < kLeastCompare ? kLeastCompare : at;
}

}  // namespace

void stepTimerBegin(board::Motion& motion) {
  motionOf = &motion;
  PORTF &= static_cast<uint8_t>(~(kStep0 | kDir0 | kStep1 | kDir1));
  PORTF |= kEnable1;
  PORTD |= kEnable0;
  DDRF |= kStep0 | kDir0 | kStep1 | kDir1 | kEnable1;
  DDRD |= kEnable0;
  DDRE &= static_cast<uint8_t>(~kEstop);
  PORTE |= kEstop;  // pull-up: an open switch or a broken wire reads high (E-stop)
  GPIOR0 = GPIOR1 = 0;
  // Timer1 (axis 0) and Timer3 (axis 1) free-running at the CPU clock, their compare A the
  // steps; Timer4 counting periods (CTC, TOP = OCR4A), its compare A the period interrupt. One
  // timer per role: a compare written or a flag cleared on one never touches another's.
  TCCR1A = TCCR3A = TCCR4A = 0;
  TCCR1B = _BV(CS10);
  TCCR3B = _BV(CS30);
  OCR4A = board::kPeriodCycles - 1;
  TCCR4B = _BV(WGM42) | _BV(CS40);
  TIFR4 = _BV(OCF4A);
  TIMSK4 = _BV(OCIE4A);
}

uint32_t milliseconds() {
  uint32_t ms;
  const uint8_t sreg = SREG;
  cli();
  ms = msClock;
  SREG = sreg;
  return ms;
}

void enableDrivers(bool on) {
  if (on) {
    PORTD &= static_cast<uint8_t>(~kEnable0);
    PORTF &= static_cast<uint8_t>(~kEnable1);
  } else {
    PORTD |= kEnable0;
    PORTF |= kEnable1;
  }
}

}  // namespace firmware
}  // namespace trajlab

using namespace trajlab;
using namespace trajlab::firmware;

namespace {

// Axis 1's steps come this much before their schedule's times: two axes at the same count step at
// the same times, and one waits for the other's interrupt (about 86 cycles); led by half of it,
// each waits at most half. (The earliest step of a period stays after its start: planSteps's
// first time is at least 16 000 / 254 = 62 cycles in.)
constexpr uint16_t kAxis1LeadCycles = 43;
static_assert(board::kPeriodCycles / (2 * board::kMaxStepsPerPeriod) > kAxis1LeadCycles,
              "axis 1's first step inside its period");

// One axis at a period boundary: its last period's steps finished, DIR set, its steps armed on
// its timer (the boundary on that timer is its count less the period timer's; `lead` cycles
// earlier).
inline __attribute__((always_inline)) void armAxis(const AxisPlan& plan, StepSchedule& steps,
                                                   volatile uint8_t& left, const StepTimer& timer,
                                                   uint8_t stepBit, uint8_t dirBit, uint16_t lead) {
  flushSteps(left, stepBit);
  if (plan.negative)
    PORTF &= static_cast<uint8_t>(~dirBit);
  else
    PORTF |= dirBit;
  steps = plan.schedule;
  if (steps.left == 0) return;
  left = steps.left;
  const uint16_t sinceBoundary = TCNT4;
  const uint16_t begin = static_cast<uint16_t>(timer.count - sinceBoundary);
  steps.next = static_cast<uint16_t>(steps.next + begin - lead);
  timer.compare = compareTime(timer.count, steps.next);
  timer.flags = _BV(OCF1A);  // a match while the interrupt was off is stale (OCFnA: bit 1)
  timer.mask = _BV(OCIE1A);
}

}  // namespace

// The period boundary. Interruptible from its first instruction (the step interrupts of the
// period ending must not wait for its register saves); each axis is armed with interrupts off.
ISR(TIMER4_COMPA_vect, ISR_NOBLOCK) {
  static_assert(OCF1A == OCF3A && OCIE1A == OCIE3A, "the same bits on Timer1 and Timer3");
  msClock = msClock + 1;
  // The CPU overloaded (the last period's plan still being made, under step and serial
  // interrupts): this period arms nothing and the plan comes a period late, every step kept.
  if (planning) {
    overruns = overruns + 1;
    return;
  }
  planning = true;
  cli();
  armAxis(nextPlan[0], steps0, GPIOR0, StepTimer{TCNT1, OCR1A, TIMSK1, TIFR1}, kStep0, kDir0, 0);
  sei();
  cli();
  armAxis(nextPlan[1], steps1, GPIOR1, StepTimer{TCNT3, OCR3A, TIMSK3, TIFR3}, kStep1, kDir1,
          kAxis1LeadCycles);
  sei();
  // The next period, with the step and serial interrupts free to run meanwhile.
  int16_t pulses[board::kAxes];
  motionOf->period((PINE & kEstop) != 0, pulses);
  for (uint8_t i = 0; i < board::kAxes; ++i) {
    const bool negative = pulses[i] < 0;
    const uint8_t count = static_cast<uint8_t>(negative ? -pulses[i] : pulses[i]);
    nextPlan[i].schedule = board::planSteps(count, board::kPeriodCycles);
    nextPlan[i].negative = negative;
  }
  cli();
  planning = false;
}

// One step of an axis, in assembly: a C interrupt saves ten registers and r1 whatever it uses,
// this one four and SREG. STEP high, next += interval, the Bresenham fraction (carry a cycle at
// carryAt, else add), left − 1 in its GPIOR (the compare interrupt off at 0), the compare at next
// (moved kLateMargin ahead of the timer when next is nearly past, e.g. behind another interrupt,
// and never below kLeastCompare), STEP low. The struct offsets are StepSchedule's (checked
// below).
static_assert(offsetof(board::StepSchedule, next) == 0 &&
                  offsetof(board::StepSchedule, interval) == 2 &&
                  offsetof(board::StepSchedule, fraction) == 4 &&
                  offsetof(board::StepSchedule, carryAt) == 5 &&
                  offsetof(board::StepSchedule, add) == 6,
              "the step interrupt's offsets");
// The shortest path from STEP high to STEP low (the last step: the interrupt turned off) takes 45
// cycles (2.8 us): every preset's pulse width fits without padding.
constexpr uint32_t kStepHighCycles = 45;
static_assert(board::kStepWidthMinCycles <= kStepHighCycles, "pad the step pulse");
static_assert(kLateMargin <= 63, "adiw takes at most 63");

#define TRAJLAB_STEP_ISR(vector, steps, leftRegister, stepBit, countLow, countHigh, lowRegister, \
                         highRegister, maskRegister)                                             \
  ISR(vector, ISR_NAKED) {                                                                       \
    __asm__ __volatile__(                                                                        \
        "sbi %[port], %[bit]\n\t"                                                                \
        "push r24\n\t"                                                                           \
        "in r24, __SREG__\n\t"                                                                   \
        "push r24\n\t"                                                                           \
        "push r25\n\t"                                                                           \
        "push r26\n\t"                                                                           \
        "push r27\n\t"                                                                           \
        "lds r24, %[s]+0\n\t"                                                                    \
        "lds r25, %[s]+1\n\t"                                                                    \
        "lds r26, %[s]+2\n\t"                                                                    \
        "lds r27, %[s]+3\n\t"                                                                    \
        "add r24, r26\n\t"                                                                       \
        "adc r25, r27\n\t"                                                                       \
        "lds r26, %[s]+4\n\t"                                                                    \
        "lds r27, %[s]+5\n\t"                                                                    \
        "cp r26, r27\n\t"                                                                        \
        "brlo 1f\n\t"                                                                            \
        "sub r26, r27\n\t"                                                                       \
        "adiw r24, 1\n\t"                                                                        \
        "rjmp 2f\n"                                                                              \
        "1:\n\t"                                                                                 \
        "lds r27, %[s]+6\n\t"                                                                    \
        "add r26, r27\n"                                                                         \
        "2:\n\t"                                                                                 \
        "sts %[s]+4, r26\n\t"                                                                    \
        "sts %[s]+1, r25\n\t"                                                                    \
        "sts %[s]+0, r24\n\t"                                                                    \
        "in r26, %[left]\n\t"                                                                    \
        "dec r26\n\t"                                                                            \
        "out %[left], r26\n\t"                                                                   \
        "breq 4f\n\t"                                                                            \
        "lds r26, %[tcntLow]\n\t"                                                                \
        "lds r27, %[tcntHigh]\n\t"                                                               \
        "adiw r26, %[margin]\n\t"                                                                \
        "cp r24, r26\n\t"                                                                        \
        "cpc r25, r27\n\t"                                                                       \
        "brpl 3f\n\t"                                                                            \
        "movw r24, r26\n"                                                                        \
        "3:\n\t"                                                                                 \
        "tst r25\n\t"                                                                            \
        "brne 6f\n\t"                                                                            \
        "cpi r24, %[least]\n\t"                                                                  \
        "brsh 6f\n\t"                                                                            \
        "ldi r24, %[least]\n"                                                                    \
        "6:\n\t"                                                                                 \
        "sts %[ocrHigh], r25\n\t"                                                                \
        "sts %[ocrLow], r24\n"                                                                   \
        "5:\n\t"                                                                                 \
        "cbi %[port], %[bit]\n\t"                                                                \
        "pop r27\n\t"                                                                            \
        "pop r26\n\t"                                                                            \
        "pop r25\n\t"                                                                            \
        "pop r24\n\t"                                                                            \
        "out __SREG__, r24\n\t"                                                                  \
        "pop r24\n\t"                                                                            \
        "reti\n"                                                                                 \
        "4:\n\t"                                                                                 \
        "lds r26, %[timsk]\n\t"                                                                  \
        "andi r26, %[keep]\n\t"                                                                  \
        "sts %[timsk], r26\n\t"                                                                  \
        "rjmp 5b\n\t" ::[port] "I"(_SFR_IO_ADDR(PORTF)),                                         \
        [bit] "I"(stepBit), [s] "i"(&steps), [tcntLow] "i"(_SFR_MEM_ADDR(countLow)),             \
        [tcntHigh] "i"(_SFR_MEM_ADDR(countHigh)), [margin] "I"(kLateMargin),                     \
        [ocrLow] "i"(_SFR_MEM_ADDR(lowRegister)), [ocrHigh] "i"(_SFR_MEM_ADDR(highRegister)),    \
        [timsk] "i"(_SFR_MEM_ADDR(maskRegister)), [keep] "M"(0xFF & ~_BV(OCIE1A)),               \
        [left] "I"(_SFR_IO_ADDR(leftRegister)), [least] "M"(kLeastCompare));                     \
  }
TRAJLAB_STEP_ISR(TIMER1_COMPA_vect, steps0, GPIOR0, PF0, TCNT1L, TCNT1H, OCR1AL, OCR1AH, TIMSK1)
TRAJLAB_STEP_ISR(TIMER3_COMPA_vect, steps1, GPIOR1, PF6, TCNT3L, TCNT3H, OCR3AL, OCR3AH, TIMSK3)
