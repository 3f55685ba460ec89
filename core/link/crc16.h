#pragma once
// The frame check of the controller protocol: CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no
// reflection, no final XOR; "123456789" gives 0x29B1). See
// resources/protocol/trajlab-controller-protocol.md.

#include <cstdint>
#include <span>

namespace trajlab {

// The CRC-16/CCITT-FALSE of `bytes`, continued from `crc` (0xFFFF for a fresh check).
std::uint16_t crc16(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0xFFFF);

}  // namespace trajlab
