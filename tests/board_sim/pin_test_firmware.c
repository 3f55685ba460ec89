// A tiny ATmega2560 program for the simulated board's own tests (not TrajLab's firmware): it
// echoes every byte on USART0 (500 000 baud, U2X, UBRR0 3) and, from the first 'g' received, runs
// 100 periods of a 1 kHz Timer1 interrupt: each period 3 steps on axis 0 (DIR high) and 1 on
// axis 1 (DIR low), 2 µs wide, the drivers enabled while it runs; an E-stop input (PE5 high, with
// the pull-up on) stops the steps at once. Pins as core/board/board_pins.h.

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <util/delay.h>

#define PERIODS 100

static volatile uint8_t running;
static volatile uint8_t periods;
static volatile uint8_t received, rx;

ISR(USART0_RX_vect) {
  rx = UDR0;
  received = 1;
}

static void stepPulse(uint8_t bit) {
  PORTF |= (uint8_t)(1 << bit);
  _delay_us(2);
  PORTF &= (uint8_t)~(1 << bit);
  _delay_us(2);
}

ISR(TIMER1_COMPA_vect) {
  if (!running) return;
  if ((PINE & (1 << PE5)) || periods >= PERIODS) {  // E-stop, or done: drivers off
    running = 0;
    PORTD |= (1 << PD7);
    PORTF |= (1 << PF2);
    return;
  }
  stepPulse(PF0);
  stepPulse(PF0);
  stepPulse(PF0);
  stepPulse(PF6);
  ++periods;
}

int main(void) {
  // Pins: STEP, DIR outputs low; ENABLE outputs high (off); PE5 input with its pull-up.
  DDRF = (1 << PF0) | (1 << PF1) | (1 << PF6) | (1 << PF7) | (1 << PF2);
  PORTF = (1 << PF2);
  DDRD = (1 << PD7);
  PORTD = (1 << PD7);
  DDRE &= (uint8_t) ~(1 << PE5);
  PORTE |= (1 << PE5);
  // USART0: 500 000 baud with U2X, 8N1.
  UCSR0A = (1 << U2X0);
  UBRR0 = 3;
  UCSR0B = (1 << RXEN0) | (1 << TXEN0) | (1 << RXCIE0);
  UCSR0C = (1 << UCSZ01) | (1 << UCSZ00);
  // Timer1: CTC, prescaler 8, 2000 counts: 1 kHz.
  OCR1A = 1999;
  TCCR1B = (1 << WGM12) | (1 << CS11);
  TIMSK1 = (1 << OCIE1A);
  sei();
  for (;;) {
    // Asleep until an interrupt (the timer's or a byte's): simavr then skips the idle cycles.
    cli();
    if (!received) {
      sleep_enable();
      sei();
      sleep_cpu();
      sleep_disable();
    }
    sei();
    if (!received) continue;
    const uint8_t byte = rx;
    received = 0;
    if (byte == 'g' && !running && periods == 0 && !(PINE & (1 << PE5))) {
      PORTF |= (1 << PF1);  // axis 0 positive, axis 1 negative (PF7 low)
      _delay_us(10);
      PORTD &= (uint8_t) ~(1 << PD7);
      PORTF &= (uint8_t) ~(1 << PF2);
      running = 1;
    }
    while (!(UCSR0A & (1 << UDRE0))) {
    }
    UDR0 = byte;
  }
}
