#include "link/frame.h"

#include <cstdio>

#include "common/error.h"
#include "link/crc16.h"

namespace trajlab {

namespace {

// A CRC as the spec writes it: "0x29B1".
std::string crcText(std::uint16_t crc) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%04X", crc);
  return text;
}

std::string sizeRule(MessageType type) {
  const PayloadSize size = payloadSize(type);
  if (size.entry == 0) return std::to_string(size.fixed) + " bytes";
  if (size.minEntries == 0)  // HELLO: 44 or 60
    return std::to_string(size.fixed) + " or " + std::to_string(size.fixed + size.entry) + " bytes";
  return std::to_string(size.fixed) + " + " + std::to_string(size.entry) + "·k bytes, k ≥ 1";
}

std::string notAllowedSize(MessageType type, std::size_t length) {
  return std::to_string(length) + " bytes is not a payload size " + std::string(messageName(type)) +
         " allows (" + sizeRule(type) + ")";
}

void putU16(std::vector<std::uint8_t>& out, std::uint16_t value) {
  out.push_back(static_cast<std::uint8_t>(value & 0xFF));
  out.push_back(static_cast<std::uint8_t>(value >> 8));
}

std::uint16_t getU16(const std::uint8_t* bytes) {
  return static_cast<std::uint16_t>(bytes[0] | (bytes[1] << 8));
}

}  // namespace

std::vector<std::uint8_t> encodeFrame(const Frame& frame) {
  if (!payloadSizeFits(frame.type, frame.payload.size()))
    throw Error(std::string(messageName(frame.type)) + ": payload of " +
                notAllowedSize(frame.type, frame.payload.size()));
  return frameBytes(static_cast<std::uint8_t>(frame.type), frame.sequence, frame.payload);
}

std::vector<std::uint8_t> frameBytes(std::uint8_t type, std::uint16_t sequence,
                                     std::span<const std::uint8_t> payload) {
  std::vector<std::uint8_t> out{kSync0, kSync1};
  out.reserve(kFrameHeaderSize + payload.size() + kFrameTrailerSize);
  putU16(out, static_cast<std::uint16_t>(payload.size()));
  out.push_back(type);
  putU16(out, sequence);
  out.insert(out.end(), payload.begin(), payload.end());
  putU16(out, crc16(std::span(out).subspan(2)));
  return out;
}

void FrameDecoder::feed(std::span<const std::uint8_t> bytes) {
  if (start_ > 4096 && start_ * 2 > input_.size()) {
    input_.erase(input_.begin(), input_.begin() + static_cast<std::ptrdiff_t>(start_));
    start_ = 0;
  }
  input_.insert(input_.end(), bytes.begin(), bytes.end());
}

std::optional<DecodedItem> FrameDecoder::next() {
  const std::size_t size = input_.size();
  while (start_ < size &&
         !(input_[start_] == kSync0 && start_ + 1 < size && input_[start_ + 1] == kSync1)) {
    if (input_[start_] == kSync0 && start_ + 1 == size) return std::nullopt;  // half a sync
    if (!resyncing_) ++garbage_;
    ++start_;
  }
  if (start_ == size) return std::nullopt;
  resyncing_ = false;
  if (garbage_ > 0) {
    const std::size_t bytes = garbage_;
    garbage_ = 0;
    return MalformedFrame{
        FrameFault::GarbageBeforeSync, bytes,
        "garbage before sync: " + std::to_string(bytes) + " bytes that belong to no frame"};
  }
  if (size - start_ < kFrameHeaderSize) return std::nullopt;
  const std::uint8_t* header = input_.data() + start_;
  const std::size_t length = getU16(header + 2);
  const std::uint8_t typeByte = header[4];
  if (length > kMaxPayloadSize)
    return reject(FrameFault::Oversize, kFrameHeaderSize,
                  "oversize: length " + std::to_string(length) + " exceeds the largest payload, " +
                      std::to_string(kMaxPayloadSize) + " bytes");
  const std::optional<MessageType> type = messageTypeOf(typeByte);
  if (!type)
    return reject(FrameFault::UnknownType, kFrameHeaderSize,
                  "unknown type: " + typeByteText(typeByte) + " is no message's");
  if (!payloadSizeFits(*type, length))
    return reject(FrameFault::BadLength, kFrameHeaderSize,
                  "bad length: " + notAllowedSize(*type, length));
  const std::size_t total = kFrameHeaderSize + length + kFrameTrailerSize;
  if (size - start_ < total) return std::nullopt;
  const std::uint16_t received = getU16(header + kFrameHeaderSize + length);
  const std::uint16_t computed = crc16(std::span(header + 2, kFrameHeaderSize - 2 + length));
  if (received != computed)
    return reject(FrameFault::BadCrc, total,
                  "bad CRC: " + std::string(messageName(*type)) + " frame says " +
                      crcText(received) + ", its bytes give " + crcText(computed));
  Frame frame{
      *type, getU16(header + 5),
      std::vector<std::uint8_t>(header + kFrameHeaderSize, header + kFrameHeaderSize + length)};
  start_ += total;
  return frame;
}

std::optional<MalformedFrame> FrameDecoder::flush() {
  const std::size_t left = input_.size() - start_;
  std::optional<MalformedFrame> result;
  if (left >= 2 && input_[start_] == kSync0 && input_[start_ + 1] == kSync1)
    result = MalformedFrame{
        FrameFault::Truncated, left,
        "truncated: the input ended " + std::to_string(left) + " bytes into a frame"};
  else if (garbage_ + left > 0)
    result = MalformedFrame{FrameFault::GarbageBeforeSync, garbage_ + left,
                            "garbage before sync: " + std::to_string(garbage_ + left) +
                                " bytes that belong to no frame"};
  input_.clear();
  start_ = 0;
  garbage_ = 0;
  resyncing_ = false;
  return result;
}

std::optional<DecodedItem> FrameDecoder::reject(FrameFault fault, std::size_t bytes,
                                                std::string message) {
  ++start_;
  resyncing_ = true;
  return MalformedFrame{fault, bytes, std::move(message)};
}

}  // namespace trajlab
