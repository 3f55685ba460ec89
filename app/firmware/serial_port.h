#pragma once
// USART0 (the Mega's USB serial) at 500 000 baud, 8N1, U2X (UBRR0 = 3: exact at 16 MHz), with a
// receive ring the RX interrupt fills and a transmit ring the main loop drains into the UART
// (`serialPump`: no transmit interrupt, so the step interrupts never wait behind one). The
// rings' indices are bytes: each is written by one side only and read whole.

#include <stdint.h>

namespace trajlab {
namespace firmware {

void serialBegin();
// The received bytes waiting, up to `capacity`, into `bytes`; how many.
uint8_t serialRead(uint8_t* bytes, uint8_t capacity);
// Queues `size` bytes, pumping while the transmit ring is full.
void serialWrite(void* context, const uint8_t* bytes, uint16_t size);
// The next queued byte into the UART when it has room (every main loop turn).
void serialPump();

}  // namespace firmware
}  // namespace trajlab
