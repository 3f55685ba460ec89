#include "board_harness.h"

#include <gtest/gtest.h>

#include <variant>

#include "board/board_limits.h"

namespace trajlab::board_test {

BoardHarness::BoardHarness() : controller_(&BoardHarness::collect, this) {
  controller_.linkUp(nowMs_);
}

void BoardHarness::collect(void* context, const std::uint8_t* bytes, std::uint16_t size) {
  auto* self = static_cast<BoardHarness*>(context);
  self->output_.emplace_back(bytes, bytes + size);
}

void BoardHarness::send(const Frame& frame) {
  sendBytes(encodeFrame(frame));
}

void BoardHarness::sendBytes(const std::vector<std::uint8_t>& bytes) {
  controller_.receive(bytes.data(), static_cast<std::uint16_t>(bytes.size()), nowMs_);
}

void BoardHarness::run(int ms) {
  for (int i = 0; i < ms; ++i) {
    int16_t pulses[board::kAxes];
    controller_.motion().period(estop, pulses);
    periods.push_back({pulses[0], pulses[1]});
    ++nowMs_;
    controller_.poll(nowMs_);
  }
}

std::vector<Frame> BoardHarness::replies() {
  // The board writes each frame whole: each is one frame of link's FrameDecoder.
  std::vector<Frame> frames;
  for (const auto& bytes : output_) {
    FrameDecoder decoder;
    decoder.feed(bytes);
    auto item = decoder.next();
    if (!item) {
      ADD_FAILURE() << "the board wrote a part of a frame";
    } else if (const auto* frame = std::get_if<Frame>(&*item)) {
      frames.push_back(*frame);
    } else {
      ADD_FAILURE() << "the board sent bytes TrajLab's decoder rejects: "
                    << std::get<MalformedFrame>(*item).message;
    }
    EXPECT_FALSE(decoder.next()) << "the board wrote more than a frame at once";
  }
  output_.clear();
  return frames;
}

void BoardHarness::config(std::uint16_t sequence, const Config& message) {
  send({MessageType::Config, sequence, encodePayload(message)});
}

void BoardHarness::ticks(std::uint16_t sequence, std::uint32_t first,
                         const std::vector<std::array<std::int16_t, 2>>& pulses) {
  send({MessageType::Ticks, sequence, encodePayload(Ticks{first, pulses})});
}

void BoardHarness::command(MessageType type, std::uint16_t sequence) {
  send({type, sequence, {}});
}

Status BoardHarness::lastStatus(const std::vector<Frame>& frames) {
  for (auto it = frames.rbegin(); it != frames.rend(); ++it)
    if (it->type == MessageType::Status) return decodeStatus(it->payload);
  ADD_FAILURE() << "no STATUS";
  return {};
}

std::vector<Ack> BoardHarness::acks(const std::vector<Frame>& frames) {
  std::vector<Ack> out;
  for (const Frame& frame : frames)
    if (frame.type == MessageType::Ack) out.push_back(decodeAck(frame.payload));
  return out;
}

std::vector<Nak> BoardHarness::naks(const std::vector<Frame>& frames) {
  std::vector<Nak> out;
  for (const Frame& frame : frames)
    if (frame.type == MessageType::Nak) out.push_back(decodeNak(frame.payload));
  return out;
}

Config tickConfig(std::uint32_t runLength, std::array<std::int32_t, 2> start,
                  std::uint32_t linkTimeoutMs) {
  Config config;
  config.mode = StreamMode::Ticks;
  config.linkTimeoutMs = linkTimeoutMs;
  for (std::size_t i = 0; i < 2; ++i)
    config.axes[i] = {start[i], board::kMaxPulseRate, board::kMaxPulseAccel};
  config.runLength = runLength;
  return config;
}

}  // namespace trajlab::board_test
