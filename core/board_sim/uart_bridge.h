#pragma once
// A USART of the simulated board bridged to a pseudo-terminal, as the Mega's USB serial is to a
// host: the host opens the slave (/dev/pts/N) as a serial port. Bytes from the host enter the
// USART one byte time apart (8N1 at the baud rate) and only while its receive buffer has room;
// the board's bytes go to the host as the USART sends them, and are lost while no host has the
// port open (a real board's are too). The host's side is watched: connected when the slave is
// open, and "left" once it was open and is closed again (POLLHUP on the master appears only
// while no slave is open: the pair's own slave is closed right after openpty for that).

#include <cstdint>
#include <deque>
#include <functional>
#include <string>

#include "board_sim/avr_board.h"

struct avr_uart_t;

namespace trajlab {

class UartBridge {
 public:
  // One byte passed, host → board (`fromHost`) or board → host, at `cycle`.
  using ByteTap = std::function<void(std::uint8_t byte, bool fromHost, std::uint64_t cycle)>;

  // Bridges USART `uart` ('0' … '3') of `board` at `baud` [bit/s]. Throws Error "cannot open a
  // pseudo-terminal: reason".
  UartBridge(AvrBoard& board, char uart, std::uint32_t baud, ByteTap tap = {});
  UartBridge(const UartBridge&) = delete;
  UartBridge& operator=(const UartBridge&) = delete;
  ~UartBridge();

  // What a host opens: "/dev/pts/7".
  const std::string& slavePath() const { return slavePath_; }

  // Moves bytes between the pty and the USART and updates the host's state: call between runs
  // of the core (often: the host's bytes wait in the pty until then).
  void service();

  bool hostConnected() const { return connected_; }
  // The host had the port open and closed it: the end of the input.
  bool hostLeft() const { return left_; }
  // The cycle the host was first seen connected (0 before).
  std::uint64_t connectedAtCycle() const { return connectedAt_; }
  // Board bytes lost because no host had the port open [bytes].
  std::uint64_t bytesLost() const { return lost_; }

 private:
  static std::uint64_t feed(avr_t* avr, std::uint64_t when, void* param);
  static void boardByte(avr_irq_t* irq, std::uint32_t value, void* param);
  void readHost();
  void writeHost();

  AvrBoard& board_;
  avr_uart_t* uart_ = nullptr;  // simavr's USART (its receive FIFO tells the room)
  avr_irq_t* input_ = nullptr;  // bytes into the USART
  std::uint64_t byteCycles_;    // one byte on the wire [cycles]
  ByteTap tap_;
  int master_ = -1;  // the pty's board end (non-blocking)
  std::string slavePath_;
  std::deque<std::uint8_t> fromHost_, toHost_;
  bool feeding_ = false;  // the byte-time timer is scheduled
  bool connected_ = false, left_ = false;
  std::uint64_t connectedAt_ = 0, lost_ = 0;
};

}  // namespace trajlab
