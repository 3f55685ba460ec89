#include "controller/link_form.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QStackedWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include "common/error.h"
#include "transport/link_address.h"
#include "transport/serial_ports.h"

namespace trajlab {

namespace {

const QString kTcpPrefix = QStringLiteral("tcp://");

}  // namespace

LinkForm::LinkForm(QWidget* parent)
    : QWidget(parent),
      transport_(new QComboBox),
      pages_(new QStackedWidget),
      tcp_(new QLineEdit),
      device_(new QComboBox),
      refresh_(new QToolButton),
      baud_(new QLineEdit),
      problem_(new QLabel) {
  // The transport.
  transport_->addItem(tr("TCP"), static_cast<int>(Transport::Tcp));
  transport_->addItem(tr("Serial"), static_cast<int>(Transport::Serial));
  transport_->setToolTip(tr("What carries the link to the controller"));

  // TCP: host and port.
  tcp_->setText("127.0.0.1:");
  tcp_->setPlaceholderText("127.0.0.1:PORT");
  tcp_->setToolTip(tr("The controller's TCP address, HOST:PORT (an emulator prints it)"));
  auto* tcpPage = new QWidget;
  auto* tcpRow = new QHBoxLayout(tcpPage);
  tcpRow->setContentsMargins(0, 0, 0, 0);
  tcpRow->addWidget(new QLabel(tr("host:port")));
  tcpRow->addWidget(tcp_, 1);

  // Serial: the ports found or a typed device, and the baud rate.
  device_->setEditable(true);
  device_->setInsertPolicy(QComboBox::NoInsert);
  device_->setMinimumContentsLength(12);
  device_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  device_->lineEdit()->setPlaceholderText("/dev/ttyUSB0");
  device_->setToolTip(
      tr("The serial device: a port found, or type a path (pseudo-terminals such "
         "as /dev/pts/3 are not listed)"));
  refresh_->setText("⟳");
  refresh_->setToolTip(tr("Look for serial ports again"));
  baud_->setText(QString::number(kDefaultBaud));
  baud_->setMaximumWidth(baud_->fontMetrics().horizontalAdvance("4000000") + 16);
  baud_->setToolTip(tr("Baud rate [bit/s], %1 to %2 (8 data bits, no parity, 1 stop bit)")
                        .arg(kMinBaud)
                        .arg(kMaxBaud));
  auto* serialPage = new QWidget;
  auto* serialRow = new QHBoxLayout(serialPage);
  serialRow->setContentsMargins(0, 0, 0, 0);
  serialRow->addWidget(device_, 1);
  serialRow->addWidget(refresh_);
  serialRow->addWidget(new QLabel(tr("baud")));
  serialRow->addWidget(baud_);

  pages_->addWidget(tcpPage);
  pages_->addWidget(serialPage);
  pages_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Maximum);

  // The problem line under the fields, plain and red.
  problem_->setWordWrap(true);
  problem_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  problem_->setStyleSheet("color: #b00020;");
  problem_->hide();

  auto* row = new QHBoxLayout;
  row->addWidget(transport_);
  row->addWidget(pages_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(row);
  layout->addWidget(problem_);

  connect(transport_, &QComboBox::currentIndexChanged, this, [this](int index) {
    pages_->setCurrentIndex(index);
    showProblem({});
  });
  connect(refresh_, &QToolButton::clicked, this, &LinkForm::refreshPorts);
  connect(tcp_, &QLineEdit::returnPressed, this, &LinkForm::submitted);
  connect(baud_, &QLineEdit::returnPressed, this, &LinkForm::submitted);
  connect(device_->lineEdit(), &QLineEdit::returnPressed, this, &LinkForm::submitted);
  refreshPorts();
}

LinkForm::Transport LinkForm::transport() const {
  return static_cast<Transport>(transport_->currentData().toInt());
}

QString LinkForm::typedAddress() const {
  if (transport() == Transport::Tcp) {
    const QString typed = tcp_->text().trimmed();
    return typed.startsWith(kTcpPrefix, Qt::CaseInsensitive) ? typed : kTcpPrefix + typed;
  }
  return "serial:" + device_->currentText().trimmed() + "@" + baud_->text().trimmed();
}

std::optional<std::string> LinkForm::address() {
  try {
    const std::string text = parseLinkAddress(typedAddress().toStdString()).text();
    showProblem({});
    return text;
  } catch (const Error& e) {
    showProblem(QString::fromStdString(e.what()));
    return std::nullopt;
  }
}

QString LinkForm::problem() const {
  return problem_->text();
}

void LinkForm::showProblem(const QString& message) {
  problem_->setText(message);
  problem_->setVisible(!message.isEmpty());
}

void LinkForm::setTcp(const QString& hostPort) {
  QString text = hostPort.trimmed();
  if (text.startsWith(kTcpPrefix, Qt::CaseInsensitive)) text.remove(0, kTcpPrefix.size());
  transport_->setCurrentIndex(static_cast<int>(Transport::Tcp));
  tcp_->setText(text);
}

void LinkForm::setSerial(const QString& device, int baud) {
  transport_->setCurrentIndex(static_cast<int>(Transport::Serial));
  device_->setEditText(device);
  baud_->setText(QString::number(baud));
}

void LinkForm::setEditable(bool editable) {
  for (QWidget* w : std::initializer_list<QWidget*>{transport_, tcp_, device_, refresh_, baud_})
    w->setEnabled(editable);
}

void LinkForm::refreshPorts() {
  const QString typed = device_->currentText();
  device_->clear();
  for (const std::string& port : availableSerialPorts())
    device_->addItem(QString::fromStdString(port));
  device_->setEditText(typed.isEmpty() && device_->count() > 0 ? device_->itemText(0) : typed);
}

}  // namespace trajlab
