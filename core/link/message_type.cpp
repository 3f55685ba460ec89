#include "link/message_type.h"

#include <cstdio>

namespace trajlab {

std::optional<MessageType> messageTypeOf(std::uint8_t byte) {
  if (const MessageDescriptor* message = findMessage(byte)) return message->type;
  return std::nullopt;
}

std::string_view messageName(MessageType type) {
  return describe(type).name;
}

PayloadSize payloadSize(MessageType type) {
  return describe(type).size;
}

bool payloadSizeFits(MessageType type, std::size_t length) {
  const PayloadSize size = payloadSize(type);
  if (size.entry == 0) return length == size.fixed;
  if (length < size.fixed || (length - size.fixed) % size.entry != 0) return false;
  const std::size_t entries = (length - size.fixed) / size.entry;
  return entries >= size.minEntries && entries <= size.maxEntries;
}

std::string typeByteText(std::uint8_t byte) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02X", byte);
  return text;
}

}  // namespace trajlab
