#pragma once
// USART0 (the Mega's USB serial) at 500 000 baud, 8N1, U2X (UBRR0 = 3: exact at 16 MHz), with a
// receive ring the RX interrupt fills and a transmit ring the data-register-empty interrupt
// drains. The rings' indices are bytes: each is written by one side only and read whole.

#include <stdint.h>

namespace trajlab {
namespace firmware {

void serialBegin();
// The next received byte into `byte`; false when none is waiting.
bool serialRead(uint8_t& byte);
// Queues `size` bytes, waiting while the transmit ring is full.
void serialWrite(void* context, const uint8_t* bytes, uint16_t size);

}  // namespace firmware
}  // namespace trajlab
