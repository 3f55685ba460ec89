#pragma once
// The message types of the controller protocol, version 1, and the payload sizes each allows
// (resources/protocol/trajlab-controller-protocol.md, "Messages").

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace trajlab {

// The type byte of a frame.
enum class MessageType : std::uint8_t {
  Hello = 0x01,      // controller → host: version, axes, timer period, buffer capacity
  Config = 0x02,     // host → controller: mode, method, axis limits, link timeout
  Knots = 0x03,      // host → controller: a batch of timed knots (knot mode)
  Ticks = 0x04,      // host → controller: a batch of per-axis pulse counts (tick mode)
  Start = 0x05,      // host → controller: begin executing the buffer
  Stop = 0x06,       // host → controller: controlled deceleration to rest
  Estop = 0x07,      // host → controller: emergency stop
  Status = 0x08,     // controller → host: state, counters, buffer, faults
  Ack = 0x09,        // controller → host: a sequenced frame accepted, with the credit
  Nak = 0x0A,        // controller → host: a sequenced frame refused, with the reason
  Heartbeat = 0x0B,  // both ways: the link is alive
};

// The type of the type byte `byte`, or nothing for a byte no message has.
std::optional<MessageType> messageTypeOf(std::uint8_t byte);

// The name of `type` as the spec writes it: "HELLO", "TICKS".
std::string_view messageName(MessageType type);

// The payload sizes `type` allows: `fixed` [bytes] plus a whole number ≥ 1 of `entry` [bytes]
// entries when `entry` > 0 (KNOTS, TICKS), exactly `fixed` otherwise.
struct PayloadSize {
  std::size_t fixed;  // bytes before the entries (the whole payload when entry is 0)
  std::size_t entry;  // bytes per entry, 0 for a fixed-size payload
};

// The payload size rule of `type`.
PayloadSize payloadSize(MessageType type);

// Whether `length` [bytes] is a payload size `type` allows.
bool payloadSizeFits(MessageType type, std::size_t length);

}  // namespace trajlab
