#include "link/messages.h"

#include <string>
#include <utility>

#include "common/error.h"
#include "common/limits.h"
#include "link/message_type.h"
#include "link/method_code.h"
#include "link/wire_fields.h"

namespace trajlab {

namespace {

WireReader reader(std::span<const std::uint8_t> payload, MessageType type) {
  return WireReader(payload, messageName(type), payloadSize(type).fixed);
}

// Refuses a KNOTS or TICKS of `count` entries when a frame cannot hold them.
void checkEntryCount(MessageType type, std::size_t count) {
  const std::size_t most = payloadSize(type).maxEntries;
  if (count < 1 || count > most)
    throw Error(std::string(messageName(type)) + ": " + std::to_string(count) +
                " entries, a frame holds 1 to " + std::to_string(most));
}

// Reads the header of KNOTS or TICKS (first index, count, reserved) and checks the size.
std::size_t readEntryHeader(WireReader& in, MessageType type, std::uint32_t& first) {
  first = in.u32("first");
  const std::size_t count = in.u16("count");
  in.u16("reserved");
  const PayloadSize size = payloadSize(type);
  if (count < 1 || count > size.maxEntries)
    in.fail("count = " + std::to_string(count) + ", a frame holds 1 to " +
            std::to_string(size.maxEntries));
  const std::size_t needed = size.fixed + count * size.entry;
  if (in.size() != needed)
    in.fail("count = " + std::to_string(count) + " needs " + std::to_string(needed) +
            " payload bytes, the payload has " + std::to_string(in.size()));
  return count;
}

void writeEntryHeader(WireWriter& out, std::uint32_t first, std::size_t count) {
  out.u32(first);
  out.u16(static_cast<std::uint16_t>(count));
  out.u16(0);
}

template <class Empty>
Empty decodeEmpty(std::span<const std::uint8_t> payload, MessageType type) {
  reader(payload, type).finish();
  return Empty{};
}

}  // namespace

bool runsMode(const Hello& hello, StreamMode mode) {
  return (hello.modes & (mode == StreamMode::Ticks ? kModeTicks : kModeKnots)) != 0;
}

std::string modesText(std::uint8_t modes) {
  std::string text;
  if (modes & kModeTicks) text = "ticks";
  if (modes & kModeKnots) text += text.empty() ? "knots" : ", knots";
  return text.empty() ? "none" : text;
}

std::vector<std::uint8_t> encodePayload(const Hello& message) {
  if (message.name.size() > kHelloNameSize)
    throw Error("HELLO: name \"" + message.name + "\" has " + std::to_string(message.name.size()) +
                " characters, at most " + std::to_string(kHelloNameSize));
  WireWriter out;
  out.u16(message.protocolVersion);
  out.u8(kAxes);
  // Version 1's offset 3 is reserved; its HELLO ends after the axes.
  const bool version1 = message.protocolVersion == kOldestProtocolVersion;
  out.u8(version1 ? 0 : message.modes);
  out.u32(message.timerPeriodUs);
  out.u32(message.bufferCapacity);
  for (const AxisInfo& axis : message.axes) {
    out.f64(axis.pulsesPerRad);
    out.u32(axis.maxPulseRate);
    out.u32(axis.maxPulseAccel);
  }
  if (!version1) out.chars(message.name, kHelloNameSize);
  return out.take();
}

Hello decodeHello(std::span<const std::uint8_t> payload) {
  // The version first (the first field of every version): it says how long the HELLO is.
  const PayloadSize size = payloadSize(MessageType::Hello);
  WireReader head(payload, "HELLO", size.fixed + size.entry);
  const std::uint16_t version = head.u16("protocol_version");
  if (version != kOldestProtocolVersion && version != kProtocolVersion)
    head.fail("protocol_version = " + std::to_string(version) +
              ", must be 1 or 2 (the versions TrajLab speaks)");
  const bool version1 = version == kOldestProtocolVersion;
  WireReader in(payload, "HELLO", version1 ? size.fixed : size.fixed + size.entry);
  Hello message;
  message.protocolVersion = in.u16("protocol_version");
  const unsigned axes = in.u8("axes");
  const unsigned modes = in.u8(version1 ? "reserved" : "modes");
  message.timerPeriodUs = in.u32("timer_period_us");
  message.bufferCapacity = in.u32("buffer_capacity");
  for (std::size_t i = 0; i < kAxes; ++i) {
    message.axes[i].pulsesPerRad = in.f64({"pulses_per_rad", i});
    message.axes[i].maxPulseRate = in.u32({"max_pulse_rate", i});
    message.axes[i].maxPulseAccel = in.u32({"max_pulse_accel", i});
  }
  if (!version1) message.name = in.chars("name", kHelloNameSize);
  in.finish();
  if (axes != kAxes) in.fail("axes = " + std::to_string(axes) + ", versions 1 and 2 have 2");
  message.modes = version1 ? kModesAll : static_cast<std::uint8_t>(modes);
  if (!version1 && (modes == 0 || (modes & ~kModesAll) != 0))
    in.fail("modes = " + typeByteText(static_cast<std::uint8_t>(modes)) +
            ", must set bit 0x01 (ticks), 0x02 (knots) or both, and no other bit");
  // What a controller announces bounds everything the host plans and waits for: a value outside
  // these rules (spec, HELLO) makes the plan meaningless or a deadline endless.
  const auto require = [&](bool ok, const FieldName& field, const std::string& value,
                           const char* rule) {
    if (!ok) in.fail(field.str() + " = " + value + ", must be " + rule);
  };
  require(message.timerPeriodUs >= 1 && message.timerPeriodUs <= kMaxTimerPeriodUs,
          "timer_period_us", std::to_string(message.timerPeriodUs),
          "from 1 to 1000000 us (at most a second)");
  require(message.bufferCapacity >= 1, "buffer_capacity", std::to_string(message.bufferCapacity),
          "at least 1 entry");
  for (std::size_t i = 0; i < kAxes; ++i) {
    const AxisInfo& axis = message.axes[i];
    require(axis.pulsesPerRad >= kMinPulsesPerRad && axis.pulsesPerRad <= kMaxPulsesPerRad,
            {"pulses_per_rad", i}, fmt(axis.pulsesPerRad),
            "from 1 to 1e9 pulses/rad (a pulse from 1 rad down to 1 nrad)");
    require(axis.maxPulseRate >= 1, {"max_pulse_rate", i}, std::to_string(axis.maxPulseRate),
            "at least 1 pulse/s");
    require(axis.maxPulseAccel >= 1, {"max_pulse_accel", i}, std::to_string(axis.maxPulseAccel),
            "at least 1 pulse/s^2 (a safe stop ramps down at it)");
  }
  return message;
}

std::vector<std::uint8_t> encodePayload(const Config& message) {
  WireWriter out;
  out.u8(static_cast<std::uint8_t>(message.mode));
  out.u8(message.method);
  out.u8(static_cast<std::uint8_t>(message.space));
  out.u8(static_cast<std::uint8_t>(message.elbow));
  out.u16(message.blockSize);
  out.u16(0);
  out.u32(message.linkTimeoutMs);
  out.f64(message.blendRatio);
  out.f64(message.l1);
  out.f64(message.l2);
  for (const AxisConfig& axis : message.axes) {
    out.i32(axis.startPulses);
    out.u32(axis.maxPulseRate);
    out.u32(axis.maxPulseAccel);
  }
  out.f64(message.alpha);
  out.u32(message.runLength);
  return out.take();
}

Config decodeConfig(std::span<const std::uint8_t> payload) {
  WireReader in = reader(payload, MessageType::Config);
  Config message;
  const unsigned mode = in.u8("mode");
  message.method = in.u8("method");
  const unsigned space = in.u8("knot_space");
  message.elbow = static_cast<std::int8_t>(in.u8("elbow"));
  message.blockSize = in.u16("block_size");
  in.u16("reserved");
  message.linkTimeoutMs = in.u32("link_timeout_ms");
  message.blendRatio = in.f64("blend_ratio");
  message.l1 = in.f64("l1");
  message.l2 = in.f64("l2");
  for (std::size_t i = 0; i < kAxes; ++i) {
    message.axes[i].startPulses = in.i32({"start_pulses", i});
    message.axes[i].maxPulseRate = in.u32({"max_pulse_rate", i});
    message.axes[i].maxPulseAccel = in.u32({"max_pulse_accel", i});
  }
  message.alpha = in.f64("alpha");
  message.runLength = in.u32("run_length");
  in.finish();
  if (mode != 1 && mode != 2)
    in.fail("mode = " + std::to_string(mode) + " is not 1 (ticks) or 2 (knots)");
  message.mode = static_cast<StreamMode>(mode);
  const bool knots = message.mode == StreamMode::Knots;
  if (knots ? !methodOfCode(message.method) : message.method != 0)
    in.fail("method = " + std::to_string(message.method) +
            (knots ? " is not a method code (1 to " + std::to_string(maxMethodCode()) + ")"
                   : std::string(" must be 0 in tick mode")));
  if (space > 1)
    in.fail("knot_space = " + std::to_string(space) + " is not 0 (joint) or 1 (Cartesian)");
  message.space = static_cast<KnotSpace>(space);
  if (message.elbow != 1 && message.elbow != -1)
    in.fail("elbow = " + std::to_string(message.elbow) + " is not 1 or -1");
  if (message.alpha < 0) in.fail("alpha = " + fmt(message.alpha) + " must be 0 or positive");
  // The planner's ranges (knot mode only: tick mode ignores these fields).
  if (knots) {
    if (message.blockSize < 1)
      in.fail("block_size = 0, must be from 1 to 65535 knots in knot mode");
    if (!(message.blendRatio > 0 && message.blendRatio <= 0.5))
      in.fail("blend_ratio = " + fmt(message.blendRatio) +
              ", must be above 0 and at most 0.5 in knot mode");
    if (message.alpha > limits::kMaxAlpha)
      in.fail("alpha = " + fmt(message.alpha) + ", must be at most " + fmt(limits::kMaxAlpha) +
              " rad/s^2 in knot mode");
    for (const auto& [field, length] : {std::pair{"l1", message.l1}, {"l2", message.l2}})
      if (message.space == KnotSpace::Cartesian &&
          !(length > 0 && length <= limits::kMaxLinkLength))
        in.fail(std::string(field) + " = " + fmt(length) + ", must be above 0 and at most " +
                fmt(limits::kMaxLinkLength) + " m in Cartesian knot mode");
  }
  const std::uint32_t fewest = knots ? 2 : 1;
  if (message.runLength < fewest)
    in.fail("run_length = " + std::to_string(message.runLength) + " must be at least " +
            std::to_string(fewest) + (knots ? " knots" : " tick"));
  return message;
}

std::vector<std::uint8_t> encodePayload(const Knots& message) {
  checkEntryCount(MessageType::Knots, message.knots.size());
  WireWriter out;
  writeEntryHeader(out, message.firstIndex, message.knots.size());
  for (const Knot& knot : message.knots) {
    out.f64(knot.time);
    for (double position : knot.position) out.f64(position);
  }
  return out.take();
}

Knots decodeKnots(std::span<const std::uint8_t> payload) {
  WireReader in = reader(payload, MessageType::Knots);
  Knots message;
  const std::size_t count = readEntryHeader(in, MessageType::Knots, message.firstIndex);
  message.knots.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    message.knots[k].time = in.f64({"time", k});
    for (std::size_t i = 0; i < kAxes; ++i)
      message.knots[k].position[i] = in.f64({"position", k, i});
  }
  in.finish();
  return message;
}

std::vector<std::uint8_t> encodePayload(const Ticks& message) {
  checkEntryCount(MessageType::Ticks, message.pulses.size());
  WireWriter out;
  writeEntryHeader(out, message.firstTick, message.pulses.size());
  for (const auto& period : message.pulses)
    for (std::int16_t pulses : period) out.i16(pulses);
  return out.take();
}

Ticks decodeTicks(std::span<const std::uint8_t> payload) {
  WireReader in = reader(payload, MessageType::Ticks);
  Ticks message;
  const std::size_t count = readEntryHeader(in, MessageType::Ticks, message.firstTick);
  message.pulses.resize(count);
  for (std::size_t k = 0; k < count; ++k)
    for (std::size_t i = 0; i < kAxes; ++i) message.pulses[k][i] = in.i16({"pulses", k, i});
  in.finish();
  return message;
}

std::vector<std::uint8_t> encodePayload(const Start&) {
  return {};
}
std::vector<std::uint8_t> encodePayload(const Stop&) {
  return {};
}
std::vector<std::uint8_t> encodePayload(const Estop&) {
  return {};
}
Start decodeStart(std::span<const std::uint8_t> payload) {
  return decodeEmpty<Start>(payload, MessageType::Start);
}
Stop decodeStop(std::span<const std::uint8_t> payload) {
  return decodeEmpty<Stop>(payload, MessageType::Stop);
}
Estop decodeEstop(std::span<const std::uint8_t> payload) {
  return decodeEmpty<Estop>(payload, MessageType::Estop);
}

std::vector<std::uint8_t> encodePayload(const Status& message) {
  WireWriter out;
  out.u8(static_cast<std::uint8_t>(message.state));
  out.u8(0);
  out.u16(message.faults);
  out.u16(message.lastSequence);
  out.u16(message.lastAccepted);
  out.u32(message.executedTicks);
  out.u32(message.bufferFill);
  out.u32(message.bufferFree);
  for (std::int32_t pulses : message.pulses) out.i32(pulses);
  return out.take();
}

Status decodeStatus(std::span<const std::uint8_t> payload) {
  WireReader in = reader(payload, MessageType::Status);
  Status message;
  const unsigned state = in.u8("state");
  in.u8("reserved");
  message.faults = in.u16("faults");
  message.lastSequence = in.u16("last_sequence");
  message.lastAccepted = in.u16("last_accepted");
  message.executedTicks = in.u32("executed_ticks");
  message.bufferFill = in.u32("buffer_fill");
  message.bufferFree = in.u32("buffer_free");
  for (std::size_t i = 0; i < kAxes; ++i) message.pulses[i] = in.i32({"pulses", i});
  in.finish();
  if (state > 5) in.fail("state = " + std::to_string(state) + " is no state (0 to 5)");
  message.state = static_cast<ControllerState>(state);
  if ((message.faults & ~kFaultsKnown) != 0)
    in.fail("faults = " + std::to_string(message.faults) + " has bits no fault has (known: 31)");
  return message;
}

std::vector<std::uint8_t> encodePayload(const Ack& message) {
  WireWriter out;
  out.u16(message.sequence);
  out.u16(0);
  out.u32(message.credit);
  return out.take();
}

Ack decodeAck(std::span<const std::uint8_t> payload) {
  WireReader in = reader(payload, MessageType::Ack);
  Ack message;
  message.sequence = in.u16("sequence");
  in.u16("reserved");
  message.credit = in.u32("credit");
  in.finish();
  return message;
}

std::vector<std::uint8_t> encodePayload(const Nak& message) {
  WireWriter out;
  out.u16(message.sequence);
  out.u8(static_cast<std::uint8_t>(message.reason));
  out.u8(0);
  out.u32(message.credit);
  return out.take();
}

Nak decodeNak(std::span<const std::uint8_t> payload) {
  WireReader in = reader(payload, MessageType::Nak);
  Nak message;
  message.sequence = in.u16("sequence");
  const unsigned reason = in.u8("reason");
  in.u8("reserved");
  message.credit = in.u32("credit");
  in.finish();
  if (reason < 1 || reason > 6)
    in.fail("reason = " + std::to_string(reason) + " is no reason (1 to 6)");
  message.reason = static_cast<NakReason>(reason);
  return message;
}

std::vector<std::uint8_t> encodePayload(const Heartbeat& message) {
  WireWriter out;
  out.u32(message.timeMs);
  return out.take();
}

Heartbeat decodeHeartbeat(std::span<const std::uint8_t> payload) {
  WireReader in = reader(payload, MessageType::Heartbeat);
  Heartbeat message;
  message.timeMs = in.u32("time_ms");
  in.finish();
  return message;
}

}  // namespace trajlab
