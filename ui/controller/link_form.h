#pragma once
// Where the controller is: TCP (a host:port field) or a serial port (the ports found, or a typed
// device path such as a pseudo-terminal's /dev/pts/N, and a baud rate), composed into the link
// address core opens ("tcp://HOST:PORT", "serial:DEVICE@BAUD") and checked by core's
// parseLinkAddress, whose complaint is shown under the fields.

#include <QWidget>
#include <optional>
#include <string>

class QComboBox;
class QLabel;
class QLineEdit;
class QStackedWidget;
class QToolButton;

namespace trajlab {

class LinkForm : public QWidget {
  Q_OBJECT
 public:
  // What carries the link.
  enum class Transport { Tcp = 0, Serial = 1 };

  explicit LinkForm(QWidget* parent = nullptr);

  // The address as core's canonical text, or nothing when parseLinkAddress refuses it (its
  // message is then shown under the fields; `problem()` returns it).
  std::optional<std::string> address();
  // What the fields say before parsing: "tcp://127.0.0.1:4000", "serial:/dev/pts/3@115200".
  QString typedAddress() const;
  // The message shown under the fields ("" when none).
  QString problem() const;
  // Shows `message` under the fields (a connection failure, say); "" clears it.
  void showProblem(const QString& message);

  // Fills the fields: TCP with "HOST:PORT" (a leading "tcp://" is dropped), serial with a device
  // and a baud rate [bit/s].
  void setTcp(const QString& hostPort);
  void setSerial(const QString& device, int baud);
  Transport transport() const;
  // Enables or disables every field (while a link is open).
  void setEditable(bool editable);
  // Lists the serial ports found now (core/transport/serial_ports.h), keeping the typed device.
  void refreshPorts();

  // The fields, for tests.
  QComboBox* transportBox() const { return transport_; }
  QLineEdit* tcpField() const { return tcp_; }
  QComboBox* deviceBox() const { return device_; }
  QLineEdit* baudField() const { return baud_; }

 signals:
  void submitted();  // Enter in a field

 private:
  QComboBox* transport_;
  QStackedWidget* pages_;
  QLineEdit* tcp_;
  QComboBox* device_;
  QToolButton* refresh_;
  QLineEdit* baud_;
  QLabel* problem_;
};

}  // namespace trajlab
