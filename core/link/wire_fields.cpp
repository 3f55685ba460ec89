#include "link/wire_fields.h"

#include <bit>
#include <cmath>

#include "common/error.h"
#include "link/message_type.h"

namespace trajlab {

void WireWriter::put(std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) bytes_.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}

void WireWriter::u8(std::uint8_t value) {
  put(value, 1);
}
void WireWriter::u16(std::uint16_t value) {
  put(value, 2);
}
void WireWriter::u32(std::uint32_t value) {
  put(value, 4);
}
void WireWriter::i16(std::int16_t value) {
  put(static_cast<std::uint16_t>(value), 2);
}
void WireWriter::i32(std::int32_t value) {
  put(static_cast<std::uint32_t>(value), 4);
}
void WireWriter::f64(double value) {
  put(std::bit_cast<std::uint64_t>(value), 8);
}

void WireWriter::chars(std::string_view text, std::size_t size) {
  bytes_.insert(bytes_.end(), text.begin(), text.end());
  bytes_.resize(bytes_.size() + size - text.size(), 0);
}

std::string FieldName::str() const {
  std::string words = name_;
  for (std::size_t index : indices_)
    if (index != kNone) words += "[" + std::to_string(index) + "]";
  return words;
}

WireReader::WireReader(std::span<const std::uint8_t> bytes, std::string_view message,
                       std::size_t expected)
    : bytes_(bytes), message_(message), expected_(expected) {}

std::uint64_t WireReader::take(const FieldName& field, int bytes) {
  if (position_ + static_cast<std::size_t>(bytes) > bytes_.size())
    fail("payload of " + std::to_string(bytes_.size()) + " bytes ends inside " + field.str() +
         " (" + std::to_string(expected_) + " bytes expected)");
  std::uint64_t value = 0;
  for (int i = 0; i < bytes; ++i)
    value |= static_cast<std::uint64_t>(bytes_[position_ + static_cast<std::size_t>(i)]) << (8 * i);
  position_ += static_cast<std::size_t>(bytes);
  return value;
}

std::uint8_t WireReader::u8(const FieldName& field) {
  return static_cast<std::uint8_t>(take(field, 1));
}
std::uint16_t WireReader::u16(const FieldName& field) {
  return static_cast<std::uint16_t>(take(field, 2));
}
std::uint32_t WireReader::u32(const FieldName& field) {
  return static_cast<std::uint32_t>(take(field, 4));
}
std::int16_t WireReader::i16(const FieldName& field) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(take(field, 2)));
}
std::int32_t WireReader::i32(const FieldName& field) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(take(field, 4)));
}

double WireReader::f64(const FieldName& field) {
  const double value = std::bit_cast<double>(take(field, 8));
  if (!std::isfinite(value)) fail(field.str() + " = " + fmt(value) + " is not finite");
  return value;
}

std::string WireReader::chars(const FieldName& field, std::size_t size) {
  if (position_ + size > bytes_.size())
    fail("payload of " + std::to_string(bytes_.size()) + " bytes ends inside " + field.str() +
         " (" + std::to_string(expected_) + " bytes expected)");
  const std::span<const std::uint8_t> bytes = bytes_.subspan(position_, size);
  position_ += size;
  // Printable characters, then NUL to the end.
  std::size_t length = 0;
  while (length < size && bytes[length] != 0) ++length;
  for (std::size_t i = 0; i < size; ++i) {
    const std::uint8_t byte = bytes[i];
    if (i < length ? byte >= 0x20 && byte <= 0x7E : byte == 0) continue;
    fail(field.str() + "[" + std::to_string(i) + "] = " + typeByteText(byte) +
         ", must be printable ASCII (0x20 to 0x7E) NUL-padded on the right");
  }
  return std::string(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(length));
}

void WireReader::finish() const {
  if (position_ == bytes_.size()) return;
  fail("payload of " + std::to_string(bytes_.size()) + " bytes, " +
       std::to_string(bytes_.size() - position_) + " past the last field (" +
       std::to_string(expected_) + " bytes expected)");
}

void WireReader::fail(const std::string& what) const {
  throw Error(std::string(message_) + ": " + what);
}

}  // namespace trajlab
