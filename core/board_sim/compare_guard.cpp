#include "board_sim/compare_guard.h"

#include <avr_timer.h>
#include <sim_avr.h>
#include <sim_cycle_timers.h>
#include <sim_interrupts.h>
#include <sim_io.h>

#include <cstring>

namespace trajlab {

namespace {

// How long after an overflow the guard looks [cycles]: beyond any lateness of simavr's handling
// (an instruction, an interrupt entry), within a compare's shortest sensible distance.
constexpr std::uint64_t kWindowCycles = 32;

}  // namespace

struct CompareGuard::Timer {
  avr_t* avr = nullptr;
  avr_timer_t* timer = nullptr;
  std::array<std::uint64_t, AVR_TIMER_COMP_COUNT> firedAt{};  // each compare's last raise
  std::uint64_t overflowAt = 0;  // the last overflow's cycle (the round's start)
  std::uint64_t raised = 0;      // enabled compares the guard raised

  // An overflow: the round starts at the previous round's start plus a round.
  static void overflow(avr_irq_t*, std::uint32_t value, void* param) {
    auto* self = static_cast<Timer*>(param);
    if (!value) return;
    self->overflowAt = self->timer->tov_base + self->timer->tov_cycles;
    avr_cycle_timer_register(self->avr, kWindowCycles, check, self);
  }
  static void fired(Timer* self, int comp) { self->firedAt[comp] = self->avr->cycle; }
  static void firedA(avr_irq_t*, std::uint32_t v, void* p) {
    if (v) fired(static_cast<Timer*>(p), 0);
  }
  static void firedB(avr_irq_t*, std::uint32_t v, void* p) {
    if (v) fired(static_cast<Timer*>(p), 1);
  }
  static void firedC(avr_irq_t*, std::uint32_t v, void* p) {
    if (v) fired(static_cast<Timer*>(p), 2);
  }
  // A compare due in the round's first cycles that did not fire is raised now.
  static std::uint64_t check(avr_t* avr, std::uint64_t, void* param) {
    auto* self = static_cast<Timer*>(param);
    for (int c = 0; c < AVR_TIMER_COMP_COUNT; ++c) {
      avr_timer_comp_t& comp = self->timer->comp[c];
      if (!comp.r_ocr || comp.comp_cycles == 0 || comp.comp_cycles > kWindowCycles) continue;
      if (self->firedAt[c] >= self->overflowAt) continue;
      if (avr->cycle < self->overflowAt + comp.comp_cycles) continue;
      if (avr_regbit_get(avr, comp.interrupt.enable)) ++self->raised;  // a lost interrupt
      avr_raise_interrupt(avr, &comp.interrupt);  // the flag, for a firmware that polls it
    }
    return 0;
  }
};

CompareGuard::CompareGuard(AvrBoard& board) {
  avr_t* avr = board.avr();
  for (avr_io_t* io = avr->io_port; io; io = io->next) {
    if (!io->kind || std::strcmp(io->kind, "timer") != 0) continue;
    auto timer = std::make_unique<Timer>();
    timer->avr = avr;
    timer->timer = reinterpret_cast<avr_timer_t*>(io);
    avr_irq_register_notify(timer->timer->overflow.irq + AVR_INT_IRQ_PENDING, Timer::overflow,
                            timer.get());
    const avr_irq_notify_t fired[AVR_TIMER_COMP_COUNT] = {Timer::firedA, Timer::firedB,
                                                          Timer::firedC};
    for (int c = 0; c < AVR_TIMER_COMP_COUNT; ++c)
      if (timer->timer->comp[c].r_ocr)
        avr_irq_register_notify(timer->timer->comp[c].interrupt.irq + AVR_INT_IRQ_PENDING, fired[c],
                                timer.get());
    timers_.push_back(std::move(timer));
  }
}

CompareGuard::~CompareGuard() {
  for (const auto& timer : timers_) avr_cycle_timer_cancel(timer->avr, Timer::check, timer.get());
}

std::uint64_t CompareGuard::raised() const {
  std::uint64_t total = 0;
  for (const auto& timer : timers_) total += timer->raised;
  return total;
}

}  // namespace trajlab
