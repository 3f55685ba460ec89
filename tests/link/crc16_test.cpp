// The frame check: CRC-16/CCITT-FALSE's check value.

#include "link/crc16.h"

#include <gtest/gtest.h>

#include <string_view>

namespace trajlab {
namespace {

TEST(LinkCrc16, CheckValueOf123456789) {
  constexpr std::string_view text = "123456789";
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(text.data());
  EXPECT_EQ(crc16(std::span(bytes, text.size())), 0x29B1);
  EXPECT_EQ(crc16(std::span(bytes + 4, 5), crc16(std::span(bytes, 4))), 0x29B1);
  EXPECT_EQ(crc16({}), 0xFFFF);
}

}  // namespace
}  // namespace trajlab
