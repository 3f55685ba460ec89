#include "board/board_messages.h"

#include "board/board_limits.h"
#include "board/crc16.h"
#include "board/wire.h"

namespace trajlab {
namespace board {

uint16_t sealFrame(uint8_t* frame, Type type, uint16_t sequence, uint16_t payloadSize) {
  frame[0] = kSync0;
  frame[1] = kSync1;
  storeU16(frame + 2, payloadSize);
  frame[4] = static_cast<uint8_t>(type);
  storeU16(frame + 5, sequence);
  const uint16_t crc = crc16(frame + 2, static_cast<uint16_t>(kHeaderSize - 2 + payloadSize));
  storeU16(frame + kHeaderSize + payloadSize, crc);
  return static_cast<uint16_t>(kHeaderSize + payloadSize + kCrcSize);
}

void writeHello(uint8_t* p) {
  storeU16(p, kProtocolVersion);
  p[2] = kAxes;
  p[3] = kHelloModes;
  storeU32(p + 4, kTimerPeriodUs);
  storeU32(p + 8, kBufferCapacity);
  for (uint8_t i = 0; i < kAxes; ++i) {
    uint8_t* axis = p + 12 + 16 * i;
    storeU32(axis, static_cast<uint32_t>(kPulsesPerRadBits));
    storeU32(axis + 4, static_cast<uint32_t>(kPulsesPerRadBits >> 32));
    storeU32(axis + 8, kMaxPulseRate);
    storeU32(axis + 12, kMaxPulseAccel);
  }
  // The name, NUL-padded.
  uint8_t* name = p + 44;
  uint8_t i = 0;
  for (; kBoardName[i] != '\0' && i < kHelloNameSize; ++i)
    name[i] = static_cast<uint8_t>(kBoardName[i]);
  for (; i < kHelloNameSize; ++i) name[i] = 0;
}

void writeStatus(uint8_t* p, const StatusFields& status) {
  p[0] = static_cast<uint8_t>(status.state);
  p[1] = 0;
  storeU16(p + 2, status.faults);
  storeU16(p + 4, status.lastSequence);
  storeU16(p + 6, status.lastAccepted);
  storeU32(p + 8, status.executedTicks);
  storeU32(p + 12, status.bufferFill);
  storeU32(p + 16, status.bufferFree);
  for (uint8_t i = 0; i < kAxes; ++i)
    storeU32(p + 20 + 4 * i, static_cast<uint32_t>(status.pulses[i]));
}

void writeAck(uint8_t* p, uint16_t sequence, uint32_t credit) {
  storeU16(p, sequence);
  storeU16(p + 2, 0);
  storeU32(p + 4, credit);
}

void writeNak(uint8_t* p, uint16_t sequence, NakReason reason, uint32_t credit) {
  storeU16(p, sequence);
  p[2] = static_cast<uint8_t>(reason);
  p[3] = 0;
  storeU32(p + 4, credit);
}

void writeHeartbeat(uint8_t* p, uint32_t timeMs) {
  storeU32(p, timeMs);
}

NakReason decodeConfig(const uint8_t* p, BoardConfig& config) {
  // The mode first: a knot-mode CONFIG is for a controller with a planner.
  const uint8_t mode = p[0];
  if (mode == 2) return NakReason::WrongMode;
  const int8_t elbow = static_cast<int8_t>(p[3]);
  if (mode != 1 || p[1] != 0 || p[2] > 1 || (elbow != 1 && elbow != -1))
    return NakReason::BadPayload;
  // blend_ratio, l1, l2 and alpha: finite (their ranges are knot mode's).
  const uint8_t f64Offsets[] = {12, 20, 28, 60};
  for (uint8_t offset : f64Offsets)
    if (!f64Finite(p + offset)) return NakReason::BadPayload;
  config.linkTimeoutMs = loadU32(p + 8);
  for (uint8_t i = 0; i < kAxes; ++i) {
    const uint8_t* axis = p + 36 + 12 * i;
    AxisSetup& setup = config.axes[i];
    setup.startPulses = loadI32(axis);
    setup.maxPulseRate = loadU32(axis + 4);
    setup.maxPulseAccel = loadU32(axis + 8);
    if (setup.maxPulseRate < 1 || setup.maxPulseRate > kMaxPulseRate || setup.maxPulseAccel < 1 ||
        setup.maxPulseAccel > kMaxPulseAccel)
      return NakReason::BadPayload;
  }
  config.runLength = loadU32(p + 68);
  return config.runLength < 1 ? NakReason::BadPayload : NakReason::None;
}

bool decodeTicksHeader(const uint8_t* p, uint16_t size, uint32_t& first, uint16_t& count) {
  first = loadU32(p);
  count = loadU16(p + 4);
  return size == kTicksHeaderSize + kTickEntrySize * count;
}

}  // namespace board
}  // namespace trajlab
