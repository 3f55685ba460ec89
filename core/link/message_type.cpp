#include "link/message_type.h"

namespace trajlab {

std::optional<MessageType> messageTypeOf(std::uint8_t byte) {
  if (byte < 0x01 || byte > 0x0B) return std::nullopt;
  return static_cast<MessageType>(byte);
}

std::string_view messageName(MessageType type) {
  switch (type) {
    case MessageType::Hello:
      return "HELLO";
    case MessageType::Config:
      return "CONFIG";
    case MessageType::Knots:
      return "KNOTS";
    case MessageType::Ticks:
      return "TICKS";
    case MessageType::Start:
      return "START";
    case MessageType::Stop:
      return "STOP";
    case MessageType::Estop:
      return "ESTOP";
    case MessageType::Status:
      return "STATUS";
    case MessageType::Ack:
      return "ACK";
    case MessageType::Nak:
      return "NAK";
    case MessageType::Heartbeat:
      return "HEARTBEAT";
  }
  return "?";
}

PayloadSize payloadSize(MessageType type) {
  switch (type) {
    case MessageType::Hello:
      return {44, 0};
    case MessageType::Config:
      return {60, 0};
    case MessageType::Knots:
      return {8, 24};
    case MessageType::Ticks:
      return {8, 4};
    case MessageType::Start:
    case MessageType::Stop:
    case MessageType::Estop:
      return {0, 0};
    case MessageType::Status:
      return {28, 0};
    case MessageType::Ack:
    case MessageType::Nak:
      return {8, 0};
    case MessageType::Heartbeat:
      return {4, 0};
  }
  return {0, 0};
}

bool payloadSizeFits(MessageType type, std::size_t length) {
  const PayloadSize size = payloadSize(type);
  if (size.entry == 0) return length == size.fixed;
  return length >= size.fixed + size.entry && (length - size.fixed) % size.entry == 0;
}

}  // namespace trajlab
