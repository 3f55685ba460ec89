#pragma once
// Little-endian fixed-width fields, the only encoding of the controller protocol: WireWriter
// appends them to a payload, WireReader takes them off one and names the message and the field
// in every refusal.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace trajlab {

// Appends fields to a payload.
class WireWriter {
 public:
  // Appends `value` (1 byte).
  void u8(std::uint8_t value);
  // Appends `value` (2 bytes, little-endian).
  void u16(std::uint16_t value);
  // Appends `value` (4 bytes, little-endian).
  void u32(std::uint32_t value);
  // Appends `value` (2 bytes, two's complement, little-endian).
  void i16(std::int16_t value);
  // Appends `value` (4 bytes, two's complement, little-endian).
  void i32(std::int32_t value);
  // Appends `value` (8 bytes, IEEE 754 binary64, little-endian).
  void f64(double value);
  // Appends `text` NUL-padded to `size` bytes (`text` at most `size` bytes).
  void chars(std::string_view text, std::size_t size);
  // The payload written so far.
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  void put(std::uint64_t value, int bytes);
  std::vector<std::uint8_t> bytes_;
};

// A field's name in refusals: "first", "pulses_per_rad[1]" or "pulses[12][0]". Made into words
// only when a field is refused (a TICKS frame reads hundreds of fields, none of them refused).
class FieldName {
 public:
  FieldName(const char* name) : name_(name) {}  // NOLINT: a plain name reads as one
  FieldName(const char* name, std::size_t index) : name_(name), indices_{index, kNone} {}
  FieldName(const char* name, std::size_t index, std::size_t sub)
      : name_(name), indices_{index, sub} {}
  std::string str() const;

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  const char* name_;
  std::size_t indices_[2] = {kNone, kNone};
};

// Takes fields off a payload of message `message` ("HELLO"). A field past the end throws Error
// "HELLO: payload of 43 bytes ends inside pulse_max_accel[1] (44 bytes expected)".
class WireReader {
 public:
  // Reads `bytes`, which must outlive the reader; `expected` [bytes] is the size for messages.
  WireReader(std::span<const std::uint8_t> bytes, std::string_view message, std::size_t expected);

  // The next 1-byte field, named `field` in errors.
  std::uint8_t u8(const FieldName& field);
  // The next 2-byte unsigned field.
  std::uint16_t u16(const FieldName& field);
  // The next 4-byte unsigned field.
  std::uint32_t u32(const FieldName& field);
  // The next 2-byte signed field.
  std::int16_t i16(const FieldName& field);
  // The next 4-byte signed field.
  std::int32_t i32(const FieldName& field);
  // The next binary64 field; Error "CONFIG: blend_ratio = nan is not finite" unless finite.
  double f64(const FieldName& field);
  // The next `size`-byte text field, printable ASCII NUL-padded on the right, without its
  // padding; Error "HELLO: name[3] = 0x07, must be printable ASCII (0x20 to 0x7E) NUL-padded on
  // the right" otherwise.
  std::string chars(const FieldName& field, std::size_t size);

  // Error "HELLO: payload of 45 bytes, 1 past the last field (44 bytes expected)" unless every
  // byte was read.
  void finish() const;
  // Throws Error "MESSAGE: `what`".
  [[noreturn]] void fail(const std::string& what) const;
  // The payload size [bytes].
  std::size_t size() const { return bytes_.size(); }

 private:
  std::uint64_t take(const FieldName& field, int bytes);
  std::span<const std::uint8_t> bytes_;
  std::string_view message_;
  std::size_t expected_;
  std::size_t position_ = 0;
};

}  // namespace trajlab
