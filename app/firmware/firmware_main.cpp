// The TrajLab firmware for an Arduino Mega 2560 with a RAMPS 1.4 (core/board/board_pins.h): the
// main loop (the paper's CPU #1) feeds the controller the bytes that come and lets it report;
// the timer interrupt (step_timer.h, CPU #2) executes the ticks. Drivers are enabled only while a
// run is configured.

#include <avr/interrupt.h>

#include "board/controller.h"
#include "serial_port.h"
#include "step_timer.h"

using namespace trajlab;

namespace {

board::Controller controller(&firmware::serialWrite, nullptr);

}  // namespace

int main() {
  firmware::stepTimerBegin(controller.motion());
  firmware::serialBegin();
  sei();
  controller.linkUp(firmware::milliseconds());
  for (;;) {
    // The bytes come in chunks (a call per chunk, not per byte: the main loop keeps up with a
    // link running flat out while the step interrupts take their share).
    const uint32_t now = firmware::milliseconds();
    uint8_t chunk[64];
    for (uint8_t n = firmware::serialRead(chunk, sizeof chunk); n > 0;
         n = firmware::serialRead(chunk, sizeof chunk))
      controller.receive(chunk, n, now);
    controller.poll(now);
    firmware::serialPump();
    firmware::enableDrivers(controller.driversEnabled());
  }
}
