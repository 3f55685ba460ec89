#pragma once
// The share of the CPU each interrupt vector takes: simavr signals the vector running (its number,
// 0 for none; nested ones innermost) on entry and at RETI, and the cycles between are the
// vector's. The step timer's vectors are those that are not a USART's (TrajLab's firmware: Timer1
// compare C at each period, A and B at each step of axis 0 and 1).

#include <array>
#include <cstdint>
#include <string>

#include "board_sim/avr_board.h"

namespace trajlab {

class IsrMeter {
 public:
  static constexpr int kVectors = 57;  // the ATmega2560's, reset included

  explicit IsrMeter(AvrBoard& board);

  // Cycles spent in `vector` until `now`.
  std::uint64_t cycles(int vector, std::uint64_t now) const;
  // Whether `vector` is a USART's (the link's, not the step timer's).
  static bool isUsart(int vector);
  // avr-libc's name of a vector: "TIMER1_COMPA".
  static std::string name(int vector);

 private:
  static void running(avr_irq_t* irq, std::uint32_t value, void* param);

  AvrBoard& board_;
  std::array<std::uint64_t, kVectors> cycles_{};
  int current_ = 0;          // the vector running, 0 for none
  std::uint64_t since_ = 0;  // the cycle it began running
};

}  // namespace trajlab
