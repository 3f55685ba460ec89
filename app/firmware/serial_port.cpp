#include "serial_port.h"

#include <avr/interrupt.h>
#include <avr/io.h>

#include "board/board_pins.h"

namespace trajlab {
namespace firmware {

namespace {

// The receive ring holds 1024 bytes: a host sends a 1033-byte TICKS frame at the line's full rate
// (50 kB/s, 20.7 ms), faster than the main loop takes bytes while the step interrupts run (about
// 250 cycles a byte of the 320 a byte lasts, and less of the CPU is left), so the ring takes up
// what a frame's burst leaves behind (about 640 bytes with both axes at 40 000 steps/s); the
// frames of a stream come a quarter of a second apart. Its indices are written by one side each
// and read whole (the main loop in an atomic section). The board sends little: 128 bytes.
constexpr uint16_t kRxMask = 0x3FF;
constexpr uint8_t kTxMask = 0x7F;

uint8_t rxBuffer[kRxMask + 1];
volatile uint16_t rxHead = 0;  // written by the RX interrupt
volatile uint16_t rxTail = 0;  // written by the main loop
uint8_t txBuffer[kTxMask + 1];
uint8_t txHead = 0;  // the main loop's only
uint8_t txTail = 0;

}  // namespace

void serialBegin() {
  static_assert(board::kDoubleSpeed && board::kCpuHz / (8UL * (board::kUbrr0 + 1)) == board::kBaud,
                "UBRR0 gives the baud exactly");
  UBRR0 = board::kUbrr0;
  UCSR0A = _BV(U2X0);
  UCSR0C = _BV(UCSZ01) | _BV(UCSZ00);  // 8N1
  UCSR0B = _BV(RXEN0) | _BV(TXEN0) | _BV(RXCIE0);
}

uint8_t serialRead(uint8_t* bytes, uint8_t capacity) {
  uint16_t head;
  {
    const uint8_t sreg = SREG;
    cli();
    head = rxHead;
    SREG = sreg;
  }
  uint16_t tail = rxTail;
  uint8_t count = 0;
  while (tail != head && count < capacity) {
    bytes[count++] = rxBuffer[tail];
    tail = static_cast<uint16_t>((tail + 1) & kRxMask);
  }
  const uint8_t sreg = SREG;
  cli();
  rxTail = tail;
  SREG = sreg;
  return count;
}

void serialWrite(void*, const uint8_t* bytes, uint16_t size) {
  for (uint16_t i = 0; i < size; ++i) {
    const uint8_t next = static_cast<uint8_t>((txHead + 1) & kTxMask);
    while (next == txTail) serialPump();
    txBuffer[txHead] = bytes[i];
    txHead = next;
  }
}

void serialPump() {
  if (txTail == txHead || !(UCSR0A & _BV(UDRE0))) return;
  UDR0 = txBuffer[txTail];
  txTail = static_cast<uint8_t>((txTail + 1) & kTxMask);
}

}  // namespace firmware
}  // namespace trajlab

using namespace trajlab::firmware;

ISR(USART0_RX_vect) {
  const uint8_t byte = UDR0;
  const uint16_t head = rxHead;
  const uint16_t next = static_cast<uint16_t>((head + 1) & kRxMask);
  // A full ring drops the byte: the frame's CRC then fails and the host resends it.
  if (next == rxTail) return;
  rxBuffer[head] = byte;
  rxHead = next;
}
