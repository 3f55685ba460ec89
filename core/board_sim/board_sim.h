#pragma once
// The simulated board: TrajLab's Mega 2560 firmware on simavr's ATmega2560 at 16 MHz, paced to
// wall-clock time, its USART0 bridged to a pseudo-terminal (the address a host streams to), its
// STEP and DIR pins audited against the host's tick entries (StepAudit), the E-stop input driven
// (low from reset, high from --estop-at after the first step on), a VCD written when asked, and the
// report at the end.
//
// It ends on the end of the input — the host closed the port after having opened it; the board
// then runs on until it is at rest (drivers off and no step for a while, or its link timeout and
// ramp have had time) — or when asked (SIGTERM, SIGINT), or when the firmware stops.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace trajlab {

struct BoardSimOptions {
  std::string firmware;            // the elf
  std::optional<double> estopAtS;  // E-stop pin high this long after the host connected [s]
  std::string vcdFile;             // "": none
  bool paced = true;               // false: as fast as simavr goes (benchmarks)
};

class BoardSim {
 public:
  // Loads the firmware and opens the pseudo-terminal. Throws Error naming the firmware file (or
  // the VCD file) and what is wrong.
  explicit BoardSim(const BoardSimOptions& options);
  ~BoardSim();
  BoardSim(const BoardSim&) = delete;
  BoardSim& operator=(const BoardSim&) = delete;

  // What a host opens: "serial:/dev/pts/7@500000".
  std::string address() const;
  // Says once on `log` when the simulation falls behind wall-clock time.
  void setLog(std::function<void(const std::string&)> log);

  // Runs until the end (above); `stop` is polled between slices of simulated time. Returns why
  // it ended: "the host closed the port", "stopped by a signal", "the firmware crashed …".
  std::string run(const std::atomic<bool>& stop);

  // The report (JSON, an object: "pulses", "periods", "late_steps", …; docs in board_report.h).
  std::string reportJson(const std::string& ended) const;

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
};

}  // namespace trajlab
