#pragma once
// Little-endian fields of the controller protocol on the board: reading and writing u8 … u32 at a
// byte pointer (the AVR is little-endian too, but alignment and the host build make bytes safer).

#include <stdint.h>

namespace trajlab {
namespace board {

inline uint16_t loadU16(const uint8_t* p) {
  return static_cast<uint16_t>(p[0] | (static_cast<uint16_t>(p[1]) << 8));
}
inline uint32_t loadU32(const uint8_t* p) {
  return static_cast<uint32_t>(loadU16(p)) | (static_cast<uint32_t>(loadU16(p + 2)) << 16);
}
inline int16_t loadI16(const uint8_t* p) {
  return static_cast<int16_t>(loadU16(p));
}
inline int32_t loadI32(const uint8_t* p) {
  return static_cast<int32_t>(loadU32(p));
}

inline void storeU16(uint8_t* p, uint16_t value) {
  p[0] = static_cast<uint8_t>(value);
  p[1] = static_cast<uint8_t>(value >> 8);
}
inline void storeU32(uint8_t* p, uint32_t value) {
  storeU16(p, static_cast<uint16_t>(value));
  storeU16(p + 2, static_cast<uint16_t>(value >> 16));
}

// Whether the IEEE 754 binary64 at `p` is finite (its exponent is not all ones): checked as bits,
// since the AVR's double is 32-bit.
inline bool f64Finite(const uint8_t* p) {
  return (loadU16(p + 6) & 0x7FF0) != 0x7FF0;
}

}  // namespace board
}  // namespace trajlab
