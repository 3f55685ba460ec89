#pragma once
// A ByteLink over a serial port (QSerialPort, blocking calls only): any device path, including a
// pseudo-terminal's /dev/pts/N, at the address's baud, parity and flow control, 8 data bits and
// 1 stop bit. The port belongs to the thread that opened it. A pseudo-terminal takes any baud
// (without effect) but no parity: Linux's pty driver forces 8N1, so "…@9600,even" fails to open.
//
// Threads: QSerialPort makes Qt socket notifiers, which need a thread with a Qt event dispatcher.
// Without one (the main thread before a QCoreApplication exists, or a std::thread) the link still
// works, but Qt prints "QSocketNotifier: Can only be used with threads started with QThread" on
// open and on writes. So: create a QCoreApplication in main() before opening a serial link there
// (no event loop needed), or use the link inside a QThread.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "link/byte_link.h"
#include "transport/link_address.h"

class QSerialPort;

namespace trajlab {

// The longest a write waits for the device to take its bytes [ms]; what it has not taken stays
// queued and goes out during later reads and writes.
inline constexpr int kSerialWriteWaitMs = 20;

class SerialLink : public ByteLink {
 public:
  // Takes over an open port. `name` is what messages call the link ("serial:/dev/pts/3@500000").
  SerialLink(std::unique_ptr<QSerialPort> port, std::string name);
  ~SerialLink() override;

  std::string name() const override;

  // Throws LinkClosed "link serial:/dev/pts/3@500000 closed: …" when the device fails.
  void write(std::span<const std::uint8_t> bytes) override;

  // Throws LinkClosed "link serial:/dev/pts/3@500000 closed: read error (…)" once the device is
  // gone: an unplugged adapter, or a pseudo-terminal whose other side closed (EIO).
  std::vector<std::uint8_t> read(int waitMs) override;

  void close() override;

 private:
  [[noreturn]] void throwClosed(const std::string& why) const;

  std::unique_ptr<QSerialPort> port_;
  std::string name_;
  bool closed_ = false;  // `close` was called
};

// Opens the serial `address` and sets it up; DTR (and RTS, without RTS/CTS flow control) are
// raised where the device has them (a pseudo-terminal has not: that is not an error). Throws Error
// "cannot open serial:/dev/ttyUSB9@500000: No such file or directory", or "…: Permission error
// while locking the device (in use by another program, or no permission)" for a device that is
// already open, or "…: baud 12345: Invalid argument" for a setting the device refuses.
std::unique_ptr<SerialLink> openSerial(const LinkAddress& address);

}  // namespace trajlab
