#pragma once
// The wire messages of the controller protocol, versions 1 and 2: the one list of them (in the
// manner of MuJoCo's mjxmacro.h), in type-byte order. Everything that depends on the set of
// messages reads it: the MessageType enum and the descriptors (message_type.h), the frame decoder's
// type and size checks, the codecs' entry limits, which frames the emulator and the host sequence,
// what a host takes from a controller; tests check the spec's tables
// (resources/protocol/trajlab-controller-protocol.md, "Messages") and the fuzz dictionaries
// against it.
//
// TRAJLAB_WIRE_MESSAGES(X) calls, per message,
//   X(Enumerator, type byte, "NAME", direction, sequenced, fixed [bytes], entry [bytes], fewest,
//     most)
// where the payload is `fixed` bytes when `entry` is 0, else `fixed` + entry·k bytes with
// k = `fewest` … `most`: KNOTS and TICKS 1 … their most; HELLO 0 or 1 (its 16-byte name, so 44
// bytes in version 1, 60 in version 2). A new message takes the next type byte (and a new
// protocol version).

// clang-format off
#define TRAJLAB_WIRE_MESSAGES(X)                                            \
  X(Hello,     0x01, "HELLO",     ControllerToHost, false, 44, 16, 0,   1)  \
  X(Config,    0x02, "CONFIG",    HostToController, true,  72,  0, 0,   0)  \
  X(Knots,     0x03, "KNOTS",     HostToController, true,   8, 24, 1,  42)  \
  X(Ticks,     0x04, "TICKS",     HostToController, true,   8,  4, 1, 254)  \
  X(Start,     0x05, "START",     HostToController, true,   0,  0, 0,   0)  \
  X(Stop,      0x06, "STOP",      HostToController, true,   0,  0, 0,   0)  \
  X(Estop,     0x07, "ESTOP",     HostToController, false,  0,  0, 0,   0)  \
  X(Status,    0x08, "STATUS",    ControllerToHost, false, 28,  0, 0,   0)  \
  X(Ack,       0x09, "ACK",       ControllerToHost, false,  8,  0, 0,   0)  \
  X(Nak,       0x0A, "NAK",       ControllerToHost, false,  8,  0, 0,   0)  \
  X(Heartbeat, 0x0B, "HEARTBEAT", Both,             false,  4,  0, 0,   0)
// clang-format on
