#include "link/message_type.h"

namespace trajlab {

namespace {

// Every message type of version 1 in type-byte order (0x01 …): its name and payload size rule.
struct TypeInfo {
  std::string_view name;
  PayloadSize size;
};
constexpr TypeInfo kTypes[] = {
    {"HELLO", {44, 0}}, {"CONFIG", {72, 0}}, {"KNOTS", {8, 24}},    {"TICKS", {8, 4}},
    {"START", {0, 0}},  {"STOP", {0, 0}},    {"ESTOP", {0, 0}},     {"STATUS", {28, 0}},
    {"ACK", {8, 0}},    {"NAK", {8, 0}},     {"HEARTBEAT", {4, 0}},
};
constexpr std::size_t kTypeCount = sizeof kTypes / sizeof kTypes[0];
static_assert(kTypeCount == static_cast<std::size_t>(MessageType::Heartbeat));

const TypeInfo& infoOf(MessageType type) {
  return kTypes[static_cast<std::size_t>(type) - 1];
}

}  // namespace

std::optional<MessageType> messageTypeOf(std::uint8_t byte) {
  if (byte < 0x01 || byte > kTypeCount) return std::nullopt;
  return static_cast<MessageType>(byte);
}

std::string_view messageName(MessageType type) {
  return infoOf(type).name;
}

PayloadSize payloadSize(MessageType type) {
  return infoOf(type).size;
}

bool payloadSizeFits(MessageType type, std::size_t length) {
  const PayloadSize size = payloadSize(type);
  if (size.entry == 0) return length == size.fixed;
  return length >= size.fixed + size.entry && (length - size.fixed) % size.entry == 0;
}

}  // namespace trajlab
