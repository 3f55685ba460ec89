#include "board_sim/isr_meter.h"

#include <sim_avr.h>
#include <sim_interrupts.h>

#include "common/error.h"

namespace trajlab {

namespace {

// avr-libc's vector names of the ATmega2560 (iomxx0_1.h), by number.
constexpr const char* kNames[IsrMeter::kVectors] = {
    "RESET",        "INT0",         "INT1",         "INT2",         "INT3",         "INT4",
    "INT5",         "INT6",         "INT7",         "PCINT0",       "PCINT1",       "PCINT2",
    "WDT",          "TIMER2_COMPA", "TIMER2_COMPB", "TIMER2_OVF",   "TIMER1_CAPT",  "TIMER1_COMPA",
    "TIMER1_COMPB", "TIMER1_COMPC", "TIMER1_OVF",   "TIMER0_COMPA", "TIMER0_COMPB", "TIMER0_OVF",
    "SPI_STC",      "USART0_RX",    "USART0_UDRE",  "USART0_TX",    "ANALOG_COMP",  "ADC",
    "EE_READY",     "TIMER3_CAPT",  "TIMER3_COMPA", "TIMER3_COMPB", "TIMER3_COMPC", "TIMER3_OVF",
    "USART1_RX",    "USART1_UDRE",  "USART1_TX",    "TWI",          "SPM_READY",    "TIMER4_CAPT",
    "TIMER4_COMPA", "TIMER4_COMPB", "TIMER4_COMPC", "TIMER4_OVF",   "TIMER5_CAPT",  "TIMER5_COMPA",
    "TIMER5_COMPB", "TIMER5_COMPC", "TIMER5_OVF",   "USART2_RX",    "USART2_UDRE",  "USART2_TX",
    "USART3_RX",    "USART3_UDRE",  "USART3_TX"};

}  // namespace

IsrMeter::IsrMeter(AvrBoard& board) : board_(board) {
  avr_irq_t* any = avr_get_interrupt_irq(board.avr(), AVR_INT_ANY);
  if (!any) throw Error("simavr gives no interrupt signal");
  avr_irq_register_notify(any + AVR_INT_IRQ_RUNNING, running, this);
}

void IsrMeter::running(avr_irq_t*, std::uint32_t value, void* param) {
  auto* self = static_cast<IsrMeter*>(param);
  const std::uint64_t now = self->board_.cycle();
  if (self->current_ > 0) self->cycles_[self->current_] += now - self->since_;
  self->current_ = value < kVectors ? static_cast<int>(value) : 0;
  self->since_ = now;
}

std::uint64_t IsrMeter::cycles(int vector, std::uint64_t now) const {
  if (vector <= 0 || vector >= kVectors) return 0;
  return cycles_[vector] + (vector == current_ ? now - since_ : 0);
}

bool IsrMeter::isUsart(int vector) {
  return name(vector).rfind("USART", 0) == 0;
}

std::string IsrMeter::name(int vector) {
  return vector >= 0 && vector < kVectors ? kNames[vector] : "vector " + std::to_string(vector);
}

}  // namespace trajlab
