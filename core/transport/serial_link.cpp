#include "transport/serial_link.h"

#include <QSerialPort>
#include <algorithm>
#include <chrono>

#include "common/error.h"
#include "transport/deadline.h"

namespace trajlab {

namespace {

// Errors after which the device delivers nothing more. Qt 6.4 calls a pseudo-terminal's EIO a
// ReadError with a stale errno's text ("File exists"), so the text is not shown for reads.
bool deviceGone(QSerialPort::SerialPortError error) {
  return error == QSerialPort::ReadError || error == QSerialPort::ResourceError;
}

QSerialPort::Parity qtParity(Parity parity) {
  switch (parity) {
    case Parity::Even:
      return QSerialPort::EvenParity;
    case Parity::Odd:
      return QSerialPort::OddParity;
    case Parity::None:
      break;
  }
  return QSerialPort::NoParity;
}

QSerialPort::FlowControl qtFlow(FlowControl flow) {
  switch (flow) {
    case FlowControl::RtsCts:
      return QSerialPort::HardwareControl;
    case FlowControl::XonXoff:
      return QSerialPort::SoftwareControl;
    case FlowControl::None:
      break;
  }
  return QSerialPort::NoFlowControl;
}

}  // namespace

SerialLink::SerialLink(std::unique_ptr<QSerialPort> port, std::string name)
    : port_(std::move(port)), name_(std::move(name)) {}

SerialLink::~SerialLink() = default;

std::string SerialLink::name() const {
  return name_;
}

void SerialLink::throwClosed(const std::string& why) const {
  if (closed_) throw LinkClosed("link " + name_ + " is closed");
  throw LinkClosed("link " + name_ + " closed: " + why);
}

// --- Writing: hand the bytes to Qt, then give the device a few ms to take them ---
void SerialLink::write(std::span<const std::uint8_t> bytes) {
  if (closed_ || !port_->isOpen()) throwClosed("the port is not open");
  if (bytes.empty()) return;
  port_->clearError();
  const auto unsent = static_cast<std::size_t>(port_->bytesToWrite());
  requireReadingPeer(unsent + bytes.size(), name());
  const auto size = static_cast<qint64>(bytes.size());
  if (port_->write(reinterpret_cast<const char*>(bytes.data()), size) != size)
    throwClosed(port_->errorString().toStdString());
  // A backlog from before: the line is not keeping up; no wait (the bytes go out during reads).
  const Clock::time_point deadline =
      Clock::now() + std::chrono::milliseconds(unsent > 0 ? 0 : kSerialWriteWaitMs);
  while (port_->bytesToWrite() > 0) {
    const int left = msLeft(deadline);
    if (left == 0 || !port_->waitForBytesWritten(left)) break;
  }
  if (port_->error() == QSerialPort::WriteError || port_->error() == QSerialPort::ResourceError)
    throwClosed(port_->errorString().toStdString());
}

// --- Reading: what Qt holds, else wait for more; a gone device ends the link ---
std::vector<std::uint8_t> SerialLink::read(int waitMs) {
  if (closed_ || !port_->isOpen()) throwClosed("the port is not open");
  if (port_->bytesAvailable() == 0) {
    port_->clearError();
    port_->waitForReadyRead(std::max(waitMs, 0));
  }
  if (port_->bytesAvailable() > 0) {
    const QByteArray data = port_->read(static_cast<qint64>(kMaxReadBytes));
    return std::vector<std::uint8_t>(data.begin(), data.end());
  }
  if (deviceGone(port_->error()))
    throwClosed("read error (the device is gone, or the other side of the pseudo-terminal closed)");
  return {};
}

void SerialLink::close() {
  if (closed_) return;
  closed_ = true;
  port_->close();
}

// --- Opening: the device, then its settings; control lines are best effort ---
std::unique_ptr<SerialLink> openSerial(const LinkAddress& address) {
  const std::string name = address.text();
  const auto failure = [&](const std::string& why) {
    return Error("cannot open " + name + ": " + why);
  };
  if (address.kind != LinkKind::Serial) throw failure("not a serial address");
  auto port = std::make_unique<QSerialPort>();
  port->setPortName(QString::fromStdString(address.device));
  // Qt takes no more from the device than one read returns (a flooding peer waits in the driver).
  port->setReadBufferSize(static_cast<qint64>(kMaxReadBytes));
  if (!port->open(QIODevice::ReadWrite)) {
    const std::string why = port->errorString().toStdString();
    if (port->error() == QSerialPort::PermissionError)
      throw failure(why + " (in use by another program, or no permission)");
    throw failure(why);
  }
  const auto set = [&](bool ok, const std::string& what) {
    if (!ok) throw failure(what + ": " + port->errorString().toStdString());
  };
  set(port->setBaudRate(address.baud), "baud " + std::to_string(address.baud));
  set(port->setDataBits(QSerialPort::Data8), "8 data bits");
  set(port->setParity(qtParity(address.parity)),
      "parity " + std::string(parityName(address.parity)));
  set(port->setStopBits(QSerialPort::OneStop), "1 stop bit");
  set(port->setFlowControl(qtFlow(address.flow)),
      "flow control " + std::string(flowControlName(address.flow)));
  port->setDataTerminalReady(true);
  if (address.flow != FlowControl::RtsCts) port->setRequestToSend(true);
  port->clearError();
  return std::make_unique<SerialLink>(std::move(port), name);
}

}  // namespace trajlab
