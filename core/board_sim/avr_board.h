#pragma once
// An ATmega2560 at 16 MHz on simavr running one firmware: the elf loaded, the simulated clock
// (CPU cycles since reset), the pins and interrupt vectors as callbacks, inputs driven. A thin
// wrapper: what simavr does (the core, the peripherals) stays simavr's.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

struct avr_t;
struct avr_irq_t;

namespace trajlab {

class AvrBoard {
 public:
  // A pin's level changed: the new level and the cycle it changed at.
  using PinChange = std::function<void(bool level, std::uint64_t cycle)>;

  // Loads `elfPath` onto an ATmega2560 at `cpuHz`. Throws Error naming the file and what is
  // wrong: "cannot read firmware x.elf: No such file or directory", "firmware x.elf: not an ELF
  // file", "firmware x.elf: an ELF for machine 62, must be an AVR (83)".
  AvrBoard(const std::string& elfPath, std::uint32_t cpuHz);
  AvrBoard(const AvrBoard&) = delete;
  AvrBoard& operator=(const AvrBoard&) = delete;
  ~AvrBoard();

  avr_t* avr() const { return avr_; }
  std::uint32_t cpuHz() const { return cpuHz_; }
  // The simulated clock: cycles since reset.
  std::uint64_t cycle() const;
  // Runs the core until the clock reaches `cycle`. False when the core stopped for good (it
  // crashed or ended with interrupts off and sleeping): `stopReason` says which.
  bool runUntil(std::uint64_t cycle);
  const std::string& stopReason() const { return stopReason_; }

  // `onChange` on every change of pin `bit` of port `port` ('A' … 'L').
  void watchPin(char port, int bit, PinChange onChange);
  // Drives input pin `bit` of `port` to `level` (as an external signal, stronger than the pull-up).
  void drivePin(char port, int bit, bool level);
  // The simavr signal of a pin (for the VCD writer).
  avr_irq_t* pinSignal(char port, int bit) const;

 private:
  struct Watch {
    PinChange onChange;
    AvrBoard* board;
    int level;  // the last level seen, −1 before the first
  };
  static void pinChanged(avr_irq_t* irq, std::uint32_t value, void* param);

  avr_t* avr_ = nullptr;
  std::uint32_t cpuHz_;
  std::string stopReason_;
  std::vector<std::unique_ptr<Watch>> watches_;  // stable addresses for simavr's callbacks
  std::vector<avr_irq_t*> heldFromInterrupt_;    // INTn lines a low driven pin is kept from
};

}  // namespace trajlab
