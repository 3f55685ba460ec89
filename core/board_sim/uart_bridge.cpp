#include "board_sim/uart_bridge.h"

#include <avr_uart.h>
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <sim_avr.h>
#include <sim_cycle_timers.h>
#include <sim_io.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>

#include "common/error.h"

namespace trajlab {

namespace {

constexpr int kBitsPerByte = 10;           // 8N1: start, 8 data, stop
constexpr std::size_t kReceiveBuffer = 2;  // the USART's receive buffer (UDR and its shadow)
constexpr std::size_t kHostChunk = 4096;   // bytes taken from the pty at a time
constexpr std::size_t kHostBacklog =
    65536;  // the host's bytes held at most; the rest wait in the pty

[[noreturn]] void fail(int code) {
  throw Error(std::string("cannot open a pseudo-terminal: ") + std::strerror(code));
}

// simavr's USART `name` of `avr`.
avr_uart_t* findUart(avr_t* avr, char name) {
  for (avr_io_t* io = avr->io_port; io; io = io->next)
    if (io->kind && std::strcmp(io->kind, "uart") == 0 &&
        reinterpret_cast<avr_uart_t*>(io)->name == name)
      return reinterpret_cast<avr_uart_t*>(io);
  throw Error(std::string("simavr's atmega2560 has no USART ") + name);
}

}  // namespace

UartBridge::UartBridge(AvrBoard& board, char uart, std::uint32_t baud, ByteTap tap)
    : board_(board),
      byteCycles_(static_cast<std::uint64_t>(board.cpuHz()) * kBitsPerByte / baud),
      tap_(std::move(tap)) {
  avr_t* avr = board.avr();
  uart_ = findUart(avr, uart);
  // Binary bytes: no copy to simavr's console, no sleeping while the firmware polls.
  std::uint32_t flags = 0;
  avr_ioctl(avr, AVR_IOCTL_UART_GET_FLAGS(uart), &flags);
  flags &= ~static_cast<std::uint32_t>(AVR_UART_FLAG_STDIO | AVR_UART_FLAG_POOL_SLEEP);
  avr_ioctl(avr, AVR_IOCTL_UART_SET_FLAGS(uart), &flags);
  input_ = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ(uart), UART_IRQ_INPUT);
  avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ(uart), UART_IRQ_OUTPUT),
                          boardByte, this);

  int slave = -1;
  if (openpty(&master_, &slave, nullptr, nullptr, nullptr) != 0) fail(errno);
  char path[PATH_MAX];
  const int named = ttyname_r(slave, path, sizeof path);
  termios settings{};
  const bool raw = tcgetattr(slave, &settings) == 0 && (cfmakeraw(&settings), true) &&
                   tcsetattr(slave, TCSANOW, &settings) == 0;
  const int code = errno;
  ::close(slave);  // from now on POLLHUP tells whether a host has the slave open
  if (named != 0) fail(named);
  if (!raw) fail(code);
  slavePath_ = path;
  const int status = fcntl(master_, F_GETFL);
  if (status < 0 || fcntl(master_, F_SETFL, status | O_NONBLOCK) != 0 ||
      fcntl(master_, F_SETFD, FD_CLOEXEC) != 0)
    fail(errno);
}

UartBridge::~UartBridge() {
  if (feeding_) avr_cycle_timer_cancel(board_.avr(), feed, this);
  if (master_ >= 0) ::close(master_);
}

// One byte time: the next byte of the host's enters the USART if its buffer has room.
std::uint64_t UartBridge::feed(avr_t* avr, std::uint64_t when, void* param) {
  auto* self = static_cast<UartBridge*>(param);
  if (self->fromHost_.empty()) {
    self->feeding_ = false;
    return 0;
  }
  const uart_fifo_t& fifo = self->uart_->input;
  const std::size_t held = (fifo.write - fifo.read) & (uart_fifo_fifo_size - 1);
  if (held < kReceiveBuffer) {
    const std::uint8_t byte = self->fromHost_.front();
    self->fromHost_.pop_front();
    if (self->tap_) self->tap_(byte, true, avr->cycle);
    avr_raise_irq(self->input_, byte);
  }
  return when + self->byteCycles_;
}

void UartBridge::boardByte(avr_irq_t*, std::uint32_t value, void* param) {
  auto* self = static_cast<UartBridge*>(param);
  const auto byte = static_cast<std::uint8_t>(value);
  if (self->tap_) self->tap_(byte, false, self->board_.cycle());
  if (self->connected_)
    self->toHost_.push_back(byte);
  else
    ++self->lost_;
}

void UartBridge::readHost() {
  std::uint8_t chunk[kHostChunk];
  while (fromHost_.size() < kHostBacklog) {
    const ssize_t got = ::read(master_, chunk, sizeof chunk);
    if (got <= 0) break;  // EAGAIN: nothing now; EIO: no host
    fromHost_.insert(fromHost_.end(), chunk, chunk + got);
  }
  if (!fromHost_.empty() && !feeding_) {
    feeding_ = true;
    avr_cycle_timer_register(board_.avr(), byteCycles_, feed, this);
  }
}

void UartBridge::writeHost() {
  while (!toHost_.empty()) {
    std::uint8_t chunk[kHostChunk];
    std::size_t n = 0;
    for (; n < sizeof chunk && n < toHost_.size(); ++n) chunk[n] = toHost_[n];
    const ssize_t put = ::write(master_, chunk, n);
    if (put <= 0) break;  // the host reads slower than the line: the rest waits
    toHost_.erase(toHost_.begin(), toHost_.begin() + put);
  }
}

void UartBridge::service() {
  pollfd watch{master_, POLLIN, 0};
  ::poll(&watch, 1, 0);
  const bool open = (watch.revents & POLLHUP) == 0;
  if (open && !connected_ && !left_) {
    connected_ = true;
    connectedAt_ = board_.cycle();
  }
  if (connected_) readHost();  // before a hang-up too: what the host wrote before it left
  if (connected_ && !open) {
    connected_ = false;
    left_ = true;
    lost_ += toHost_.size();
    toHost_.clear();
  }
  if (connected_) writeHost();
}

}  // namespace trajlab
