#pragma once
// What the main loop (the paper's CPU #1) and the timer interrupt (CPU #2) share is read and
// written inside an atomic section where it is wider than a byte: on the AVR the interrupts are
// off for its duration and restored after; in the host build (the unit tests call the interrupt's
// code in turn with the main loop's) it does nothing.

#ifdef __AVR__
#include <avr/io.h>
#endif

namespace trajlab {
namespace board {

class AtomicSection {
 public:
#ifdef __AVR__
  AtomicSection() : sreg_(SREG) {
    __asm__ __volatile__("cli" ::: "memory");
  }
  ~AtomicSection() {
    SREG = sreg_;
    __asm__ __volatile__("" ::: "memory");
  }

 private:
  uint8_t sreg_;
#else
  AtomicSection() {}
  ~AtomicSection() {}
#endif
  AtomicSection(const AtomicSection&) = delete;
  AtomicSection& operator=(const AtomicSection&) = delete;
};

}  // namespace board
}  // namespace trajlab
