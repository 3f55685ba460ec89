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
    uint8_t byte;
    while (firmware::serialRead(byte)) controller.receive(byte, firmware::milliseconds());
    controller.poll(firmware::milliseconds());
    firmware::enableDrivers(controller.driversEnabled());
  }
}
