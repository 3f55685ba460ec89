#pragma once
// The messages of the controller protocol, versions 1 and 2, as typed values, each with the payload
// it is on the wire (resources/protocol/trajlab-controller-protocol.md, "Messages"). Decoding
// refuses a payload of the wrong size or a field out of its range with an Error that names the
// message and the field: "HELLO: payload of 43 bytes ends inside max_pulse_accel[1] (44 bytes
// expected)", "HELLO: buffer_capacity = 0, must be at least 1 entry".

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "link/message_type.h"

namespace trajlab {

inline constexpr std::uint16_t kProtocolVersion = 2;        // the version this codec sends
inline constexpr std::uint16_t kOldestProtocolVersion = 1;  // the oldest HELLO it still reads
inline constexpr std::size_t kAxes = 2;                     // axes of a version-1 or 2 controller
// The most entries a frame holds (the message table): 42 knots, (1024 − 8) / 24; 254 ticks,
// (1024 − 8) / 4.
inline constexpr std::size_t kMaxKnotsPerFrame = describe(MessageType::Knots).size.maxEntries;
inline constexpr std::size_t kMaxTicksPerFrame = describe(MessageType::Ticks).size.maxEntries;
// What a HELLO may announce (spec, HELLO): the longest timer period [µs] and the resolution's
// range [pulses/rad].
inline constexpr std::uint32_t kMaxTimerPeriodUs = 1'000'000;
inline constexpr double kMinPulsesPerRad = 1;
inline constexpr double kMaxPulsesPerRad = 1e9;

// The bits of HELLO's `modes` (version 2): the stream modes a controller runs.
inline constexpr std::uint8_t kModeTicks = 0x01;                    // tick mode (TICKS)
inline constexpr std::uint8_t kModeKnots = 0x02;                    // knot mode (KNOTS)
inline constexpr std::uint8_t kModesAll = kModeTicks | kModeKnots;  // a version 1 controller's
// The longest name a HELLO carries [characters] (its NUL-padded `name` field).
inline constexpr std::size_t kHelloNameSize = 16;

// One axis as the controller describes it in HELLO.
struct AxisInfo {
  double pulsesPerRad = 0;          // encoder/pulse-generator resolution [pulses/rad]
  std::uint32_t maxPulseRate = 0;   // fastest pulse rate [pulses/s]
  std::uint32_t maxPulseAccel = 0;  // largest change of the pulse rate [pulses/s²]
  bool operator==(const AxisInfo&) const = default;
};

// HELLO, controller → host: what the controller is. Version 1's 44 bytes carry no modes and no
// name (read as kModesAll and ""); version 2's 60 bytes carry both.
struct Hello {
  std::uint16_t protocolVersion = kProtocolVersion;  // the controller's protocol version
  std::uint32_t timerPeriodUs = 0;                   // the timer interrupt's period [µs]
  std::uint32_t bufferCapacity = 0;                  // ring buffer size [entries]
  std::array<AxisInfo, kAxes> axes{};                // per axis
  std::uint8_t modes = kModesAll;  // the stream modes it runs: kModeTicks, kModeKnots
  std::string name;                // printable ASCII, at most kHelloNameSize; "": no name
  bool operator==(const Hello&) const = default;
};

// What the host streams.
enum class StreamMode : std::uint8_t {
  Ticks = 1,  // pulse counts per timer period (TICKS)
  Knots = 2,  // timed knots; the controller plans between them (KNOTS)
};

// What knot positions are.
enum class KnotSpace : std::uint8_t {
  Joint = 0,      // joint angles [rad]
  Cartesian = 1,  // tool positions x, y [m]; the controller solves the inverse kinematics
};

// One axis as the host configures it.
struct AxisConfig {
  std::int32_t startPulses = 0;     // the encoder count the axis is at [pulses]
  std::uint32_t maxPulseRate = 0;   // the rate the stream stays within [pulses/s]
  std::uint32_t maxPulseAccel = 0;  // the deceleration of a safe stop [pulses/s²]
  bool operator==(const AxisConfig&) const = default;
};

// CONFIG, host → controller: the session's settings.
struct Config {
  StreamMode mode = StreamMode::Ticks;  // ticks or knots
  std::uint8_t method = 0;              // knot mode: method code 1 … 14; tick mode: 0
  KnotSpace space = KnotSpace::Joint;   // knot mode: what the positions are
  std::int8_t elbow = 1;                // +1: θ2 ∈ [0, π], −1: θ2 ∈ [−π, 0] (Cartesian)
  std::uint16_t blockSize = 0;          // knot mode: the planner's block size m [knots]
  std::uint32_t linkTimeoutMs = 0;      // no frame for this long is a link loss [ms]
  double blendRatio = 0;                // knot mode: the blend ratio tb/tf [–]
  double l1 = 0;                        // link 1 length [m] (Cartesian)
  double l2 = 0;                        // link 2 length [m] (Cartesian)
  std::array<AxisConfig, kAxes> axes{};  // per axis
  double alpha = 0;             // knot mode: LSPB-end acceleration [rad/s²], 0: by blend_ratio
  std::uint32_t runLength = 0;  // entries of the run: ticks, or knots (with the start knot)
  bool operator==(const Config&) const = default;
};

// One knot of KNOTS.
struct Knot {
  double time = 0;                       // since START [s]
  std::array<double, kAxes> position{};  // [rad] (joint) or x, y [m] (Cartesian)
  bool operator==(const Knot&) const = default;
};

// KNOTS, host → controller: consecutive knots of the run.
struct Knots {
  std::uint32_t firstIndex = 0;  // the run's index of knots[0] (0 is the first knot)
  std::vector<Knot> knots;       // 1 … kMaxKnotsPerFrame knots
  bool operator==(const Knots&) const = default;
};

// TICKS, host → controller: pulses of consecutive timer periods.
struct Ticks {
  std::uint32_t firstTick = 0;                          // the run's index of pulses[0]
  std::vector<std::array<std::int16_t, kAxes>> pulses;  // per period, per axis [pulses]
  bool operator==(const Ticks&) const = default;
};

// The controller's state.
enum class ControllerState : std::uint8_t {
  Idle = 0,        // no session: waiting for CONFIG
  Configured = 1,  // CONFIG accepted: filling the buffer, waiting for START
  Running = 2,     // executing the buffer
  Stopping = 3,    // decelerating after STOP, ESTOP or a fault
  Stopped = 4,     // at rest after the last entry or STOP
  Faulted = 5,     // at rest after a fault: START resumes, CONFIG aborts
};

// Fault bits of STATUS.
inline constexpr std::uint16_t kFaultUnderrun = 0x0001;   // the buffer ran empty while running
inline constexpr std::uint16_t kFaultLinkLoss = 0x0002;   // no frame within the link timeout
inline constexpr std::uint16_t kFaultEstop = 0x0004;      // ESTOP received
inline constexpr std::uint16_t kFaultAxisLimit = 0x0008;  // an entry beyond an axis limit
inline constexpr std::uint16_t kFaultPlan = 0x0010;       // knot mode: the planner refused
inline constexpr std::uint16_t kFaultsKnown = 0x001F;     // every fault bit of version 1

// STATUS, controller → host.
struct Status {
  ControllerState state = ControllerState::Idle;  // the state
  std::uint16_t faults = 0;                       // fault bits since the last CONFIG/START
  std::uint16_t lastSequence = 0;                 // sequence of the last frame executed whole
  std::uint16_t lastAccepted = 0;                 // sequence of the last frame accepted
  std::uint32_t executedTicks = 0;                // timer periods executed since CONFIG
  std::uint32_t bufferFill = 0;                   // entries buffered [entries]
  std::uint32_t bufferFree = 0;                   // the credit [entries]
  std::array<std::int32_t, kAxes> pulses{};       // encoder counts [pulses]
  bool operator==(const Status&) const = default;
};

// ACK, controller → host: a sequenced frame accepted (or a duplicate recognised).
struct Ack {
  std::uint16_t sequence = 0;  // the accepted frame's sequence
  std::uint32_t credit = 0;    // free buffer space after it [entries]
  bool operator==(const Ack&) const = default;
};

// Why a NAK refuses a frame.
enum class NakReason : std::uint8_t {
  OutOfSequence = 1,       // not the expected sequence: resend from Nak::sequence
  BadPayload = 2,          // the payload does not decode
  NoCredit = 3,            // more entries than the buffer has room for
  WrongState = 4,          // not allowed in the current state
  WrongMode = 5,           // KNOTS in tick mode, TICKS in knot mode, CONFIG of a mode not run
  UnsupportedVersion = 6,  // reserved: no controller of versions 1 and 2 sends it
};

// NAK, controller → host.
struct Nak {
  std::uint16_t sequence = 0;                   // the sequence the controller expects next
  NakReason reason = NakReason::OutOfSequence;  // why
  std::uint32_t credit = 0;                     // free buffer space [entries]
  bool operator==(const Nak&) const = default;
};

// Whether the controller of `hello` runs `mode`.
bool runsMode(const Hello& hello, StreamMode mode);
// The modes of HELLO's `modes` as words: "ticks", "knots", "ticks, knots".
std::string modesText(std::uint8_t modes);

// What a controller that serves another host sends a host that connects before it closes that
// host's link (spec, "One host at a time"): NAK WrongState naming sequence 0, credit 0.
inline constexpr Nak kAnotherHostServed{0, NakReason::WrongState, 0};

// HEARTBEAT, both ways.
struct Heartbeat {
  std::uint32_t timeMs = 0;  // the sender's monotonic clock [ms] (wraps)
  bool operator==(const Heartbeat&) const = default;
};

// START, STOP, ESTOP: no payload.
struct Start {
  bool operator==(const Start&) const = default;
};
struct Stop {
  bool operator==(const Stop&) const = default;
};
struct Estop {
  bool operator==(const Estop&) const = default;
};

// The payloads. KNOTS and TICKS throw Error "TICKS: 255 entries, a frame holds 1 to 254"; HELLO
// is version 1's 44 bytes for protocol version 1, else version 2's 60, and throws Error for a name
// it cannot carry ("HELLO: name \"a-name-of-seventeen\" has 19 characters, at most 16").
std::vector<std::uint8_t> encodePayload(const Hello& message);
std::vector<std::uint8_t> encodePayload(const Config& message);
std::vector<std::uint8_t> encodePayload(const Knots& message);
std::vector<std::uint8_t> encodePayload(const Ticks& message);
std::vector<std::uint8_t> encodePayload(const Start& message);
std::vector<std::uint8_t> encodePayload(const Stop& message);
std::vector<std::uint8_t> encodePayload(const Estop& message);
std::vector<std::uint8_t> encodePayload(const Status& message);
std::vector<std::uint8_t> encodePayload(const Ack& message);
std::vector<std::uint8_t> encodePayload(const Nak& message);
std::vector<std::uint8_t> encodePayload(const Heartbeat& message);

// The messages from their payloads; Error naming the message and the field otherwise. HELLO
// reads versions 1 and 2 ("HELLO: protocol_version = 3, must be 1 or 2 (the versions TrajLab
// speaks)").
Hello decodeHello(std::span<const std::uint8_t> payload);
Config decodeConfig(std::span<const std::uint8_t> payload);
Knots decodeKnots(std::span<const std::uint8_t> payload);
Ticks decodeTicks(std::span<const std::uint8_t> payload);
Start decodeStart(std::span<const std::uint8_t> payload);
Stop decodeStop(std::span<const std::uint8_t> payload);
Estop decodeEstop(std::span<const std::uint8_t> payload);
Status decodeStatus(std::span<const std::uint8_t> payload);
Ack decodeAck(std::span<const std::uint8_t> payload);
Nak decodeNak(std::span<const std::uint8_t> payload);
Heartbeat decodeHeartbeat(std::span<const std::uint8_t> payload);

}  // namespace trajlab
