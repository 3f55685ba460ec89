#pragma once
// The board's logic on the host: a Controller whose output is collected, fed frames encoded by
// TrajLab's own codec (core/link), its timer interrupt called once a simulated millisecond.

#include <array>
#include <cstdint>
#include <vector>

#include "board/controller.h"
#include "link/frame.h"
#include "link/messages.h"

namespace trajlab::board_test {

class BoardHarness {
 public:
  BoardHarness();

  // The bytes of `frame` (link's encodeFrame) in, all at the current time.
  void send(const Frame& frame);
  void sendBytes(const std::vector<std::uint8_t>& bytes);
  // `ms` periods: the timer interrupt, then the main loop's turn, each millisecond.
  void run(int ms);
  // The frames the board sent since the last call (link's FrameDecoder; a rejection fails).
  std::vector<Frame> replies();

  // Shorthands: a sequenced host frame of `type` and `sequence`.
  void config(std::uint16_t sequence, const Config& config);
  void ticks(std::uint16_t sequence, std::uint32_t first,
             const std::vector<std::array<std::int16_t, 2>>& pulses);
  void command(MessageType type, std::uint16_t sequence);

  // The last STATUS among `frames`.
  static Status lastStatus(const std::vector<Frame>& frames);
  // The ACKs / NAKs among `frames`.
  static std::vector<Ack> acks(const std::vector<Frame>& frames);
  static std::vector<Nak> naks(const std::vector<Frame>& frames);

  board::Controller& controller() { return controller_; }
  std::uint32_t nowMs() const { return nowMs_; }
  bool estop = false;  // the E-stop input the interrupt reads
  // The pulses of every period run, per axis.
  std::vector<std::array<std::int16_t, 2>> periods;

 private:
  static void collect(void* context, const std::uint8_t* bytes, std::uint16_t size);
  std::vector<std::vector<std::uint8_t>> output_;  // each write: a frame
  board::Controller controller_;
  std::uint32_t nowMs_ = 1000;
};

// A tick-mode CONFIG within the board's limits: `runLength` ticks from `start`.
Config tickConfig(std::uint32_t runLength, std::array<std::int32_t, 2> start = {0, 0},
                  std::uint32_t linkTimeoutMs = 500);

}  // namespace trajlab::board_test
