#pragma once
// The message types of the controller protocol, versions 1 and 2, and what the message table
// (message_table.h) says of each: its name, its direction, whether it is sequenced, the payload
// sizes it allows (resources/protocol/trajlab-controller-protocol.md, "Messages").

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "link/message_table.h"

namespace trajlab {

// The type byte of a frame: one enumerator per row of the message table, its value the byte.
enum class MessageType : std::uint8_t {
#define TRAJLAB_MESSAGE_ENUMERATOR(enumerator, byte, ...) enumerator = byte,
  TRAJLAB_WIRE_MESSAGES(TRAJLAB_MESSAGE_ENUMERATOR)
#undef TRAJLAB_MESSAGE_ENUMERATOR
};

// Who sends a message.
enum class MessageDirection : std::uint8_t {
  HostToController,  // only the host
  ControllerToHost,  // only the controller
  Both,              // either peer
};

// The payload sizes a message allows: `fixed` [bytes] plus k = `minEntries` … `maxEntries`
// entries of `entry` [bytes] when `entry` > 0 (KNOTS and TICKS from 1; HELLO 0 or 1, its version 2
// tail), exactly `fixed` otherwise.
struct PayloadSize {
  std::size_t fixed;       // bytes before the entries (the whole payload when entry is 0)
  std::size_t entry;       // bytes per entry, 0 for a fixed-size payload
  std::size_t minEntries;  // the fewest entries a frame holds, 0 for a fixed-size payload
  std::size_t maxEntries;  // the most entries a frame holds, 0 for a fixed-size payload
};

// One row of the message table.
struct MessageDescriptor {
  MessageType type;            // the type byte
  std::string_view name;       // as the spec writes it: "HELLO", "TICKS"
  MessageDirection direction;  // who sends it
  bool sequenced;              // numbered in sequence, acknowledged and resent until it is
  PayloadSize size;            // the payload sizes it allows
};

// The message table's rows in type-byte order.
inline constexpr MessageDescriptor kMessages[] = {
#define TRAJLAB_MESSAGE_DESCRIPTOR(enumerator, byte, name, direction, sequenced, fixed, entry, \
                                   fewest, most)                                               \
  {MessageType::enumerator,                                                                    \
   name,                                                                                       \
   MessageDirection::direction,                                                                \
   sequenced,                                                                                  \
   {fixed, entry, fewest, most}},
    TRAJLAB_WIRE_MESSAGES(TRAJLAB_MESSAGE_DESCRIPTOR)
#undef TRAJLAB_MESSAGE_DESCRIPTOR
};

// The rows are the type bytes 0x01, 0x02, … in order, so a type is its row's index + 1.
inline constexpr std::size_t kMessageCount = sizeof kMessages / sizeof kMessages[0];
constexpr bool messageTableIsDense() {
  for (std::size_t i = 0; i < kMessageCount; ++i)
    if (static_cast<std::size_t>(kMessages[i].type) != i + 1) return false;
  return true;
}
static_assert(messageTableIsDense(), "a new message takes the next type byte");

// The row of `type`, a type of the table.
constexpr const MessageDescriptor& describe(MessageType type) {
  return kMessages[static_cast<std::size_t>(type) - 1];
}

// The row of the type byte `byte`, or null for a byte no message has.
constexpr const MessageDescriptor* findMessage(std::uint8_t byte) {
  return byte >= 1 && byte <= kMessageCount ? &kMessages[byte - 1] : nullptr;
}

// The type of the type byte `byte`, or nothing for a byte no message has.
std::optional<MessageType> messageTypeOf(std::uint8_t byte);

// The name of `type` as the spec writes it: "HELLO", "TICKS".
std::string_view messageName(MessageType type);

// The payload size rule of `type`.
PayloadSize payloadSize(MessageType type);

// Whether `length` [bytes] is a payload size `type` allows (its entries are counted by the codec
// and bounded by the largest payload, frame.h).
bool payloadSizeFits(MessageType type, std::size_t length);

// A type byte (or any byte) as the spec writes it: "0x0B".
std::string typeByteText(std::uint8_t byte);

}  // namespace trajlab
