#pragma once
// The frame check of the controller protocol on the board: CRC-16/CCITT-FALSE (poly 0x1021, init
// 0xFFFF, no reflection, no final XOR; "123456789" gives 0x29B1), byte-wise without a table
// (the bit-parallel form of the shift register: about 20 AVR instructions a byte, no flash table).

#include <stdint.h>

namespace trajlab {
namespace board {

constexpr uint16_t kCrcInit = 0xFFFF;  // the register before the first byte

// The CRC register after `byte`.
inline uint16_t crc16Update(uint16_t crc, uint8_t byte) {
  crc = static_cast<uint16_t>((crc >> 8) | (crc << 8));
  crc ^= byte;
  crc ^= static_cast<uint16_t>((crc & 0xFF) >> 4);
  crc ^= static_cast<uint16_t>(crc << 12);
  crc ^= static_cast<uint16_t>((crc & 0xFF) << 5);
  return crc;
}

// The CRC of `size` bytes from `bytes`, continued from `crc`.
inline uint16_t crc16(const uint8_t* bytes, uint16_t size, uint16_t crc = kCrcInit) {
  for (uint16_t i = 0; i < size; ++i) crc = crc16Update(crc, bytes[i]);
  return crc;
}

}  // namespace board
}  // namespace trajlab
