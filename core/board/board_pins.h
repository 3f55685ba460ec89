#pragma once
// The board TrajLab's firmware runs on: an Arduino Mega 2560 (ATmega2560, 16 MHz) with a RAMPS 1.4
// shield. Its pins, their levels, the serial link and the step drivers' timing minimums, as
// constants shared by the firmware (app/firmware), its logic (core/board), its unit tests
// (tests/board) and the simulated board (core/board_sim), which reads the minimums from this
// header: the simulator is built with the same TRAJLAB_BOARD_DRIVER as the firmware it checks.
// Freestanding C++14 (avr-g++ 5.4 and the host compiler): no standard library.

#include <stdint.h>

namespace trajlab {
namespace board {

// --- The MCU ---
constexpr uint32_t kCpuHz = 16000000;  // the Mega's crystal [Hz]
constexpr const char* kMcuName = "atmega2560";

// --- The serial link: USART0 (the Mega's USB serial, simavr UART '0'), 8N1 ---
// 500 000 baud is exact at 16 MHz with U2X: 16 MHz / (8 · (3 + 1)).
constexpr uint32_t kBaud = 500000;
constexpr uint8_t kUbrr0 = 3;  // UBRR0 with U2X0 = 1
constexpr bool kDoubleSpeed = true;

// --- Pins (RAMPS 1.4 as Marlin's pins_RAMPS.h) ---
// A pin of the MCU: its port letter ('A'…'L') and bit (0…7).
struct Pin {
  char port;
  uint8_t bit;
};

// Axis 0 (joint 1, θ1): the RAMPS X driver socket.
constexpr Pin kAxis0Step = {'F', 0};    // D54 (A0)
constexpr Pin kAxis0Dir = {'F', 1};     // D55 (A1)
constexpr Pin kAxis0Enable = {'D', 7};  // D38
// Axis 1 (joint 2, θ2): the RAMPS Y driver socket.
constexpr Pin kAxis1Step = {'F', 6};    // D60 (A6)
constexpr Pin kAxis1Dir = {'F', 7};     // D61 (A7)
constexpr Pin kAxis1Enable = {'F', 2};  // D56 (A2)
// The E-stop input: the X-min endstop header's signal pin.
constexpr Pin kEstop = {'E', 5};  // D3

// --- Levels ---
// STEP: a rising edge is one step; idle low.
constexpr uint8_t kStepIdleLevel = 0;
// DIR: high = positive pulses (the axis' count goes up), low = negative.
constexpr uint8_t kDirPositiveLevel = 1;
// ENABLE: low = driver on. Drivers are on only while a run is configured (Configured, Running,
// Stopping); off in Idle, Stopped, Faulted and from reset.
constexpr uint8_t kEnableOnLevel = 0;
// E-stop: internal pull-up, a normally closed switch to GND. Low = run allowed, high = E-stop
// (an open switch or a broken wire stops).
constexpr uint8_t kEstopRunLevel = 0;
constexpr bool kEstopPullUp = true;

// --- The step drivers' timing minimums (build option TRAJLAB_BOARD_DRIVER) ---
// STEP high at least kStepWidthMinNs; DIR stable at least kDirSetupMinNs before a STEP rising edge.
#define TRAJLAB_DRIVER_A4988 1
#define TRAJLAB_DRIVER_DRV8825 2
#define TRAJLAB_DRIVER_TMC2209 3
#ifndef TRAJLAB_BOARD_DRIVER
#define TRAJLAB_BOARD_DRIVER TRAJLAB_DRIVER_DRV8825  // the safest common one
#endif

#if TRAJLAB_BOARD_DRIVER == TRAJLAB_DRIVER_A4988
constexpr const char* kDriverName = "a4988";
constexpr uint32_t kStepWidthMinNs = 1000;  // [ns]
constexpr uint32_t kDirSetupMinNs = 200;    // [ns]
#elif TRAJLAB_BOARD_DRIVER == TRAJLAB_DRIVER_DRV8825
constexpr const char* kDriverName = "drv8825";
constexpr uint32_t kStepWidthMinNs = 1900;  // [ns]
constexpr uint32_t kDirSetupMinNs = 650;    // [ns]
#elif TRAJLAB_BOARD_DRIVER == TRAJLAB_DRIVER_TMC2209
constexpr const char* kDriverName = "tmc2209";
constexpr uint32_t kStepWidthMinNs = 100;  // [ns]
constexpr uint32_t kDirSetupMinNs = 20;    // [ns]
#else
#error \
    "TRAJLAB_BOARD_DRIVER must be TRAJLAB_DRIVER_A4988, TRAJLAB_DRIVER_DRV8825 or TRAJLAB_DRIVER_TMC2209"
#endif

// The minimums in CPU cycles, rounded up (62.5 ns a cycle).
constexpr uint32_t nsToCyclesUp(uint32_t ns) {
  return (ns * (kCpuHz / 1000000) + 999) / 1000;
}
constexpr uint32_t kStepWidthMinCycles = nsToCyclesUp(kStepWidthMinNs);
constexpr uint32_t kDirSetupMinCycles = nsToCyclesUp(kDirSetupMinNs);

// --- What the board says about itself in HELLO ---
constexpr const char* kBoardName = "mega2560-ramps";  // HELLO v2 name
constexpr uint8_t kHelloModes = 0x01;                 // tick mode only

}  // namespace board
}  // namespace trajlab
