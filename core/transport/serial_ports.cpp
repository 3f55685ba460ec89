#include "transport/serial_ports.h"

#include <QSerialPortInfo>
#include <algorithm>

namespace trajlab {

std::vector<std::string> availableSerialPorts() {
  std::vector<std::string> ports;
  for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts())
    if (!info.systemLocation().isEmpty()) ports.push_back(info.systemLocation().toStdString());
  std::sort(ports.begin(), ports.end());
  ports.erase(std::unique(ports.begin(), ports.end()), ports.end());
  return ports;
}

}  // namespace trajlab
