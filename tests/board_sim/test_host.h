#pragma once
// A small host for the independent-host checks, written on core/link's codec alone (no
// core/host): it opens the board's serial device raw, asks for HELLO with HEARTBEATs, sends
// frames of its own making (at any sequence number, with a bad CRC, beyond the credit) and waits
// for the board's answers. No GoogleTest in it: the step-rate benchmark drives the board with it
// too.

#include <optional>

#include "link/frame.h"
#include "link/messages.h"
#include "raw_port.h"
#include "support/hang_deadline.h"

namespace trajlab {

class TestHost {
 public:
  explicit TestHost(const std::string& device) : port_(device) {}

  RawPort& port() { return port_; }

  // Sends `type` with `payload` at `sequence`; `badCrc` flips the CRC's last byte.
  void send(MessageType type, std::uint16_t sequence, const std::vector<std::uint8_t>& payload,
            bool badCrc = false) {
    std::vector<std::uint8_t> bytes = encodeFrame({type, sequence, payload});
    if (badCrc) bytes.back() ^= 0xFF;
    port_.write(bytes);
  }

  // The next frame of `type` from the board (others skipped), or nothing within the hang deadline.
  std::optional<Frame> next(MessageType type) {
    for (;;) {
      while (std::optional<DecodedItem> item = decoder_.next())
        if (const Frame* frame = std::get_if<Frame>(&*item); frame && frame->type == type)
          return *frame;
      port_.received.clear();
      if (!port_.readUntil([](const auto& r) { return !r.empty(); }, kHangMs)) return {};
      decoder_.feed(port_.received);
    }
  }
  // The next ACK or NAK (whichever comes first): its frame.
  std::optional<Frame> nextAnswer() {
    for (;;) {
      while (std::optional<DecodedItem> item = decoder_.next())
        if (const Frame* frame = std::get_if<Frame>(&*item);
            frame && (frame->type == MessageType::Ack || frame->type == MessageType::Nak))
          return *frame;
      port_.received.clear();
      if (!port_.readUntil([](const auto& r) { return !r.empty(); }, kHangMs)) return {};
      decoder_.feed(port_.received);
    }
  }

  // HEARTBEATs every 100 ms until a HELLO comes: its payload (nothing within the hang deadline).
  std::optional<Hello> hello() {
    for (int tries = 0; tries < kHangMs / 100; ++tries) {
      send(MessageType::Heartbeat, 0, encodePayload(Heartbeat{0}));
      port_.received.clear();
      port_.readUntil([](const auto&) { return false; }, 100);
      decoder_.feed(port_.received);
      while (std::optional<DecodedItem> item = decoder_.next())
        if (const Frame* frame = std::get_if<Frame>(&*item);
            frame && frame->type == MessageType::Hello)
          return decodeHello(frame->payload);
    }
    return {};
  }

  // A tick-mode CONFIG for `hello`'s axes: `runLength` entries, link timeout `linkTimeoutMs`.
  static Config tickConfig(const Hello& hello, std::uint32_t runLength,
                           std::uint32_t linkTimeoutMs = 500) {
    Config config;
    config.mode = StreamMode::Ticks;
    config.linkTimeoutMs = linkTimeoutMs;
    config.runLength = runLength;
    for (std::size_t a = 0; a < kAxes; ++a)
      config.axes[a] = {0, hello.axes[a].maxPulseRate, hello.axes[a].maxPulseAccel};
    return config;
  }

 private:
  RawPort port_;
  FrameDecoder decoder_;
};

}  // namespace trajlab
