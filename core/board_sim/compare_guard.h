#pragma once
// A fix for simavr 1.6's timers: at an overflow it arms the compares of the new round only if
// their time is still ahead of the cycle it handles the overflow at, which can be a few cycles
// late (the instruction or interrupt entry under way). A compare due in those first cycles (an
// OCR of 0 … 3, say) is then lost for a whole round of the timer: 4.1 ms for Timer1 at 16 MHz,
// where the real chip fires it. TrajLab's firmware schedules its period and step interrupts on a
// free-running Timer1, so it meets such values (its period grid is 128-aligned: every 512 ms
// at an offset of 3). The guard watches each timer's overflows and, a little after each one,
// raises every compare due in that window that did not fire (its interrupt only: no OCnx pin
// action, which the firmware does not use).

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "board_sim/avr_board.h"

struct avr_timer_t;

namespace trajlab {

class CompareGuard {
 public:
  // Guards every timer of `board`.
  explicit CompareGuard(AvrBoard& board);
  ~CompareGuard();
  CompareGuard(const CompareGuard&) = delete;
  CompareGuard& operator=(const CompareGuard&) = delete;

  // Compare interrupts (enabled ones) the guard raised, simavr having lost them, so far.
  std::uint64_t raised() const;

 private:
  struct Timer;
  std::vector<std::unique_ptr<Timer>> timers_;
};

}  // namespace trajlab
