#pragma once
// The host's one way to open a link: what the user typed, parsed and opened (the CLI and the GUI
// call only this).
//
// Threads and Qt: a link belongs to the thread that opened it; open it in the thread that uses it.
// TCP and pseudo-terminal links need no QCoreApplication and no event loop. A serial link works
// without them too, but Qt then warns on stderr (see serial_link.h): in main(), create a
// QCoreApplication before opening one; in a worker, use a QThread.

#include <memory>
#include <string>

#include "link/byte_link.h"

namespace trajlab {

// Opens `address` ("tcp://HOST:PORT" or "serial:DEVICE[@BAUD][,PARITY][,FLOW]"); a TCP connection
// waits up to `timeoutMs` [ms], a serial port opens at once. Throws the address's Error, or
// "cannot connect to …" / "cannot open …" (tcp_link.h, serial_link.h).
std::unique_ptr<ByteLink> openLink(const std::string& address, int timeoutMs);

}  // namespace trajlab
