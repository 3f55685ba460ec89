#pragma once
// The serial ports this machine has, as the DEVICE of a "serial:DEVICE@BAUD" address, found by
// Qt SerialPort (which stays inside core/transport: this header includes no Qt). Pseudo-terminals
// are not listed (QSerialPortInfo does not see them): a user types their /dev/pts/N path.

#include <string>
#include <vector>

namespace trajlab {

// The device paths of the serial ports present now ("/dev/ttyS0", "/dev/ttyUSB0"), sorted, each
// once; empty when there are none.
std::vector<std::string> availableSerialPorts();

}  // namespace trajlab
