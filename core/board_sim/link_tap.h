#pragma once
// The link between host and board read as it passes the simulated board's USART: the host's
// CONFIG, TICKS, STOP and ESTOP, the board's HELLO (its timer period), ACKs and STATUS. A TICKS
// frame's entries count as the board's once it acknowledges the frame (an ACK of it or of a later
// frame, or a STATUS whose last accepted sequence covers it): frames the board refused (out of
// sequence, beyond credit, bad CRC) never count. The step audit is told all of it.

#include <cstdint>
#include <map>
#include <vector>

#include "board_sim/step_audit.h"
#include "link/frame.h"

namespace trajlab {

class LinkTap {
 public:
  LinkTap(StepAudit& audit, std::uint32_t cpuHz) : audit_(audit), cpuHz_(cpuHz) {}

  // One byte at `cycle`, from the host or from the board.
  void byte(std::uint8_t value, bool fromHost, std::uint64_t cycle);

  // The board's HELLO timer period [µs] (0 before its HELLO).
  std::uint32_t timerPeriodUs() const { return timerPeriodUs_; }
  // Frames each way that did not decode (host → board, board → host).
  std::uint64_t badHostFrames() const { return badHost_; }
  std::uint64_t badBoardFrames() const { return badBoard_; }

 private:
  struct Pending {
    std::uint32_t first = 0;
    std::vector<std::array<std::int16_t, kBoardAxes>> pulses;
  };
  void hostFrame(const Frame& frame, std::uint64_t cycle);
  void boardFrame(const Frame& frame, std::uint64_t cycle);
  void accepted(std::uint16_t sequence, std::uint64_t cycle);

  StepAudit& audit_;
  std::uint32_t cpuHz_;
  FrameDecoder host_, board_;
  std::map<std::uint16_t, Pending> pending_;  // the host's TICKS not yet acknowledged, by sequence
  std::uint32_t timerPeriodUs_ = 0;
  std::uint64_t configAt_ = 0;  // the last CONFIG's cycle
  std::uint64_t badHost_ = 0, badBoard_ = 0;
};

}  // namespace trajlab
