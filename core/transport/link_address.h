#pragma once
// What a user types to name a link: "tcp://HOST:PORT" or "serial:DEVICE[@BAUD][,PARITY][,FLOW]",
// parsed into a plain value whose `text()` is the canonical form. Every bad input is an Error that
// names the address, the bad part and the rule it breaks.

#include <cstdint>
#include <string>
#include <string_view>

namespace trajlab {

// What carries the link.
enum class LinkKind {
  Tcp,     // a TCP connection
  Serial,  // a serial port (a real one, a USB adapter or a pseudo-terminal)
};

// The parity bit of a serial port.
enum class Parity { None, Even, Odd };

// The flow control of a serial port.
enum class FlowControl {
  None,     // no flow control
  RtsCts,   // hardware: the RTS and CTS lines
  XonXoff,  // software: the bytes XON 0x11 and XOFF 0x13
};

// What the address is for: a host connects, a controller (or its emulator) listens.
enum class AddressUse {
  Connect,  // port 1 to 65535
  Listen,   // port 0 to 65535 (0: the system picks a free port)
};

// The serial baud rates a link address allows [bit/s].
inline constexpr int kMinBaud = 50;
inline constexpr int kMaxBaud = 4000000;
// 500 000: a 16 MHz AVR divides it exactly (U2X, UBRR 3); 115 200 is 2 to 3.5 % off there.
inline constexpr int kDefaultBaud = 500000;

// A parsed link address. TCP uses host and port; serial uses device, baud, parity and flow (always
// 8 data bits and 1 stop bit).
struct LinkAddress {
  LinkKind kind = LinkKind::Tcp;         // what carries the link
  std::string host;                      // tcp: a name or an IP literal, without brackets
  std::uint16_t port = 0;                // tcp: the port (0 only when listening)
  std::string device;                    // serial: the device path ("/dev/ttyUSB0", "/dev/pts/3")
  int baud = kDefaultBaud;               // serial: the baud rate [bit/s]
  Parity parity = Parity::None;          // serial: the parity bit
  FlowControl flow = FlowControl::None;  // serial: the flow control

  // The canonical form: "tcp://127.0.0.1:4000", "tcp://[::1]:4000", "serial:/dev/pts/3@500000",
  // "serial:/dev/ttyUSB0@9600,even,rtscts" (parity and flow only when not none).
  std::string text() const;

  bool operator==(const LinkAddress&) const = default;
};

// Parses `text`. Throws Error naming the address, the part and the rule, e.g.
// `link address "tcp://localhost" has no port: write tcp://HOST:PORT`,
// `link address "serial:/dev/ttyS0@12x": baud "12x" must be an integer from 50 to 4000000`,
// `link address "udp://x:1": unknown scheme "udp" (known: tcp://HOST:PORT, serial:DEVICE[@BAUD])`.
// The scheme and the parity and flow words may be written in any case.
LinkAddress parseLinkAddress(std::string_view text, AddressUse use = AddressUse::Connect);

// "none", "even", "odd".
std::string_view parityName(Parity parity);

// "none", "rtscts", "xonxoff".
std::string_view flowControlName(FlowControl flow);

}  // namespace trajlab
