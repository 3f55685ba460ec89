#pragma once
// The ring buffer of tick entries the main loop fills from TICKS and the timer interrupt empties,
// one entry a period: a single producer (main loop: `push`, its `head_`) and a single consumer
// (interrupt: `pop`, its `tail_`). The indices run free (mod 65536) and are masked; each is
// written by one side only, and the other side reads it whole (an atomic section in the main
// loop; the interrupt cannot be interrupted by the main loop).

#include <stdint.h>

#include "board/atomic_section.h"
#include "board/board_limits.h"

namespace trajlab {
namespace board {

// One period's pulses per axis.
struct TickEntry {
  int16_t pulses[kAxes];
};

class TickRing {
 public:
  static_assert((kBufferCapacity & (kBufferCapacity - 1)) == 0, "a power of two");

  // --- Main loop ---
  // Entries buffered.
  uint16_t fill() const {
    uint16_t tail;
    {
      AtomicSection atomic;
      tail = tail_;
    }
    return static_cast<uint16_t>(head_ - tail);
  }
  uint16_t free() const { return static_cast<uint16_t>(kBufferCapacity - fill()); }
  // Appends an entry (the caller checked `free`); visible to the interrupt once written whole.
  void push(int16_t pulses0, int16_t pulses1) {
    TickEntry& entry = entries_[head_ & (kBufferCapacity - 1)];
    entry.pulses[0] = pulses0;
    entry.pulses[1] = pulses1;
    AtomicSection atomic;
    head_ = static_cast<uint16_t>(head_ + 1);
  }
  // Empties the ring; only while the interrupt does not take entries (at rest).
  void clear() {
    AtomicSection atomic;
    tail_ = head_;
  }

  // --- Timer interrupt ---
  // The next entry, or null when the ring is empty.
  const TickEntry* front() const {
    return head_ == tail_ ? nullptr : &entries_[tail_ & (kBufferCapacity - 1)];
  }
  void pop() { tail_ = static_cast<uint16_t>(tail_ + 1); }
  // Drops every entry buffered (a safe stop discards them).
  void discard() { tail_ = head_; }

 private:
  TickEntry entries_[kBufferCapacity];
  volatile uint16_t head_ = 0;  // written by the main loop only
  volatile uint16_t tail_ = 0;  // written by the interrupt only (and by `clear` at rest)
};

}  // namespace board
}  // namespace trajlab
