#pragma once
// The messages the board speaks (resources/protocol/trajlab-controller-protocol.md, "Messages",
// protocol version 2): it writes HELLO, STATUS, ACK, NAK and HEARTBEAT into a frame buffer and
// reads CONFIG and the TICKS header from a received payload (the entries are read in place).
// Every field is little-endian; f64 fields are handled as bits (the AVR's double is 32-bit).

#include <stdint.h>

#include "board/frame_receiver.h"
#include "board/motion.h"
#include "link/message_table.h"

namespace trajlab {
namespace board {

// The type bytes, from the one message table.
enum class Type : uint8_t {
#define TRAJLAB_BOARD_TYPE(enumerator, byte, ...) enumerator = byte,
  TRAJLAB_WIRE_MESSAGES(TRAJLAB_BOARD_TYPE)
#undef TRAJLAB_BOARD_TYPE
};

// A message's fixed part and its entry [bytes], from the one message table.
constexpr uint16_t fixedSize(Type type) {
  switch (type) {
#define TRAJLAB_BOARD_FIXED(enumerator, byte, name, direction, sequenced, fixed, ...) \
  case Type::enumerator:                                                              \
    return fixed;
    TRAJLAB_WIRE_MESSAGES(TRAJLAB_BOARD_FIXED)
#undef TRAJLAB_BOARD_FIXED
  }
  return 0;
}
constexpr uint16_t entrySize(Type type) {
  switch (type) {
#define TRAJLAB_BOARD_ENTRY(enumerator, byte, name, direction, sequenced, fixed, entry, ...) \
  case Type::enumerator:                                                                     \
    return entry;
    TRAJLAB_WIRE_MESSAGES(TRAJLAB_BOARD_ENTRY)
#undef TRAJLAB_BOARD_ENTRY
  }
  return 0;
}

// Payload sizes the board writes or reads whole [bytes].
constexpr uint8_t kHelloNameSize = entrySize(Type::Hello);                // version 2's one entry
constexpr uint16_t kHelloSize = fixedSize(Type::Hello) + kHelloNameSize;  // version 2
constexpr uint16_t kStatusSize = fixedSize(Type::Status);
constexpr uint16_t kAckSize = fixedSize(Type::Ack);
constexpr uint16_t kNakSize = fixedSize(Type::Nak);
constexpr uint16_t kHeartbeatSize = fixedSize(Type::Heartbeat);
constexpr uint16_t kConfigSize = fixedSize(Type::Config);
constexpr uint16_t kTicksHeaderSize = fixedSize(Type::Ticks);
constexpr uint16_t kTickEntrySize = entrySize(Type::Ticks);
static_assert(kHelloSize == 60 && kStatusSize == 28 && kConfigSize == 72 && kTickEntrySize == 4,
              "the board's payload layouts (board_messages.cpp) are these sizes");
// The largest frame the board sends: a HELLO.
constexpr uint16_t kMaxSentFrame = kHeaderSize + kHelloSize + kCrcSize;

// Why a NAK refuses a frame.
enum class NakReason : uint8_t {
  None = 0,  // not refused
  OutOfSequence = 1,
  BadPayload = 2,
  NoCredit = 3,
  WrongState = 4,
  WrongMode = 5,
  UnsupportedVersion = 6,
};

// The states of STATUS.
enum class State : uint8_t {
  Idle = 0,
  Configured = 1,
  Running = 2,
  Stopping = 3,
  Stopped = 4,
  Faulted = 5,
};

// STATUS's fields.
struct StatusFields {
  State state;
  uint16_t faults;
  uint16_t lastSequence;
  uint16_t lastAccepted;
  uint32_t executedTicks;
  uint32_t bufferFill;
  uint32_t bufferFree;
  int32_t pulses[kAxes];
};

// CONFIG as a tick-mode board keeps it.
struct BoardConfig {
  uint32_t linkTimeoutMs = 0;
  AxisSetup axes[kAxes];
  uint32_t runLength = 0;
};

// Writes the header and the CRC around the `payloadSize` bytes at frame + 7; the frame's size.
uint16_t sealFrame(uint8_t* frame, Type type, uint16_t sequence, uint16_t payloadSize);

// The payloads, written at `p`.
void writeHello(uint8_t* p);
void writeStatus(uint8_t* p, const StatusFields& status);
void writeAck(uint8_t* p, uint16_t sequence, uint32_t credit);
void writeNak(uint8_t* p, uint16_t sequence, NakReason reason, uint32_t credit);
void writeHeartbeat(uint8_t* p, uint32_t timeMs);

// CONFIG's 72 bytes at `p` read into `config`: NakReason::None, or why it is refused: WrongMode
// for a knot-mode CONFIG (mode 2: the board announces ticks only), BadPayload for a field outside
// its rule (mode, method 0, knot_space, elbow, f64 fields finite, run_length ≥ 1, max_pulse_rate
// and max_pulse_accel 1 … HELLO's); the knot-mode ranges are not checked (tick mode ignores them).
NakReason decodeConfig(const uint8_t* p, BoardConfig& config);

// TICKS's header at `p` of a payload of `size` bytes (a size TICKS allows): false when its
// count is not the payload's entries.
bool decodeTicksHeader(const uint8_t* p, uint16_t size, uint32_t& first, uint16_t& count);

}  // namespace board
}  // namespace trajlab
