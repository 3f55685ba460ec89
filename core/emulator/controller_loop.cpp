#include "emulator/controller_loop.h"

#include <chrono>
#include <deque>
#include <thread>

#include "link/frame.h"

namespace trajlab {

namespace {

using Clock = std::chrono::steady_clock;
using Micros = std::chrono::microseconds;

constexpr Micros kStatusPeriod{100'000};    // STATUS / HEARTBEAT [µs]
constexpr Micros kStarvedDefault{200'000};  // fast mode, no link timeout: patience [µs]

// Bytes waiting for their time (the injected delay).
struct Delayed {
  Clock::time_point due;
  std::vector<std::uint8_t> bytes;
};

class Server {
 public:
  Server(ByteLink& link, ControllerEmulator& controller, FaultInjector& faults,
         const EmulatorOptions& options)
      : link_(link),
        controller_(controller),
        faults_(faults),
        options_(options),
        period_(controller.hello().timerPeriodUs) {}

  void run(const std::atomic<bool>& stop) {
    // The host is greeted; the clocks start.
    const Clock::time_point begin = Clock::now();
    nextTick_ = begin;
    nextStatus_ = begin + kStatusPeriod;
    lastFrame_ = begin;
    faults_.linkStarted(begin);
    controller_.linkUp();
    while (!stop && open_) {
      sendOutput();
      receive(waitTime());
      deliverDue();
      watchLink();
      if (open_ && faults_.disconnectDue(Clock::now())) {
        link_.close();
        lose("disconnected: the --disconnect-every period ended (injected)");
      }
      runTimer();
      if (Clock::now() >= nextStatus_) {
        controller_.statusTimer();
        nextStatus_ += kStatusPeriod;
      }
    }
    // A controller in motion comes to rest before the next host is served.
    while (controller_.moving()) {
      if (options_.fast) {
        controller_.timerInterrupt();
      } else {
        runTimer();
        std::this_thread::sleep_for(Micros(period_ / 2 + 1));
      }
    }
    if (open_) sendOutput();
  }

 private:
  // How long reading may wait [ms]: until the next timer period (real time; within the last
  // millisecond before it, the loop sleeps to it first, so that it never spins), not at all
  // (fast and fed), else up to 10 ms.
  int waitTime() const {
    if (!controller_.moving()) return 10;
    if (options_.fast) return controller_.starved() ? 1 : 0;
    const Clock::duration ahead = nextTick_ - Clock::now();
    if (ahead < std::chrono::milliseconds(1)) {
      std::this_thread::sleep_for(ahead);
      return 0;
    }
    return static_cast<int>(
        std::min<long>(std::chrono::duration_cast<std::chrono::milliseconds>(ahead).count(), 10));
  }

  void receive(int waitMs) {
    const Clock::time_point now = Clock::now();
    if (now < stallUntil_) {
      // Not reading: the bytes wait in the system's buffers.
      std::this_thread::sleep_for(
          std::min<Clock::duration>(stallUntil_ - now, std::chrono::milliseconds(waitMs)));
      return;
    }
    std::vector<std::uint8_t> bytes;
    try {
      bytes = link_.read(waitMs);
    } catch (const LinkClosed& e) {
      lose(e.what());
      return;
    }
    if (!bytes.empty()) lastBytes_ = Clock::now();
    decoder_.feed(bytes);
    while (std::optional<DecodedItem> item = decoder_.next()) {
      if (const auto* malformed = std::get_if<MalformedFrame>(&*item)) {
        controller_.rejected(*malformed);
        continue;
      }
      arrived(std::get<Frame>(*item));
      if (!open_) return;
    }
    // A frame begun and left unfinished for 50 ms is truncated.
    if (bytes.empty() && Clock::now() - lastBytes_ > std::chrono::milliseconds(50))
      if (std::optional<MalformedFrame> rest = decoder_.flush()) controller_.rejected(*rest);
  }

  // A good frame off the wire: the injector decides what the controller gets.
  void arrived(const Frame& frame) {
    ++received_;
    const FaultSettings& settings = faults_.settings();
    inject(frame, FrameDirection::ToController, inbound_);
    if (settings.stallMs > 0 && received_ == settings.stallAfter)
      stallUntil_ = Clock::now() + std::chrono::milliseconds(settings.stallMs);
    if (settings.disconnectAfter && received_ >= *settings.disconnectAfter) {
      // What was received is the controller's; then the link is gone.
      for (Delayed& delayed : inbound_) delayed.due = Clock::now();
      deliverDue();
      link_.close();
      lose("disconnected after " + std::to_string(received_) + " frames (injected)");
    }
  }

  // `frame` through the injector into `queue`, due after the injected delay (dropped: not at all).
  void inject(const Frame& frame, FrameDirection direction, std::deque<Delayed>& queue) {
    std::optional<std::vector<std::uint8_t>> bytes = faults_.pass(direction, encodeFrame(frame));
    if (!bytes) return;
    queue.push_back(
        {Clock::now() + std::chrono::milliseconds(faults_.settings().delayMs), std::move(*bytes)});
  }

  // Frames whose delay is over, through the controller's own decoder.
  void deliverDue() {
    const Clock::time_point now = Clock::now();
    while (!inbound_.empty() && inbound_.front().due <= now) {
      controllerDecoder_.feed(inbound_.front().bytes);
      inbound_.pop_front();
      while (std::optional<DecodedItem> item = controllerDecoder_.next()) {
        if (const auto* malformed = std::get_if<MalformedFrame>(&*item)) {
          controller_.rejected(*malformed);
        } else {
          lastFrame_ = now;
          controller_.receive(std::get<Frame>(*item));
        }
      }
    }
  }

  // No frame within the session's link timeout while running: a link loss.
  void watchLink() {
    const std::uint32_t timeout = controller_.linkTimeoutMs();
    if (timeout == 0 || controller_.state() != ControllerState::Running) return;
    if (Clock::now() - lastFrame_ > std::chrono::milliseconds(timeout)) {
      controller_.linkLost("no frame for " + std::to_string(timeout) + " ms");
      lastFrame_ = Clock::now();
    }
  }

  void runTimer() {
    const Clock::time_point now = Clock::now();
    if (!controller_.moving()) {
      nextTick_ = now;
      starvedSince_.reset();
      return;
    }
    if (!options_.fast) {
      for (; nextTick_ <= now && controller_.moving(); nextTick_ += Micros(period_))
        controller_.timerInterrupt();
      return;
    }
    // Fast: periods back to back while fed (a bounded batch, then the link is read again).
    for (int n = 0; n < 4096 && controller_.moving(); ++n) {
      if (controller_.starved()) {
        if (!starvedSince_) starvedSince_ = now;
        const std::uint32_t timeout = controller_.linkTimeoutMs();
        const Clock::duration patience =
            timeout > 0 ? Clock::duration(std::chrono::milliseconds(timeout)) : kStarvedDefault;
        if (now - *starvedSince_ < patience) return;
      }
      starvedSince_.reset();
      controller_.timerInterrupt();
    }
  }

  void sendOutput() {
    for (const Frame& frame : controller_.takeOutput())
      inject(frame, FrameDirection::ToHost, outbound_);
    const Clock::time_point now = Clock::now();
    try {
      while (!outbound_.empty() && outbound_.front().due <= now) {
        link_.write(outbound_.front().bytes);
        outbound_.pop_front();
      }
    } catch (const LinkClosed& e) {
      lose(e.what());
    }
  }

  void lose(const std::string& why) {
    open_ = false;
    controller_.linkLost(why);
  }

  ByteLink& link_;
  ControllerEmulator& controller_;
  FaultInjector& faults_;
  EmulatorOptions options_;
  std::uint32_t period_;            // [µs]
  FrameDecoder decoder_;            // the wire
  FrameDecoder controllerDecoder_;  // what the controller gets, after the injector
  std::deque<Delayed> inbound_, outbound_;
  Clock::time_point nextTick_, nextStatus_, lastFrame_, lastBytes_, stallUntil_;
  std::optional<Clock::time_point> starvedSince_;
  long received_ = 0;
  bool open_ = true;
};

}  // namespace

void serveHost(ByteLink& link, ControllerEmulator& controller, FaultInjector& faults,
               const EmulatorOptions& options, const std::atomic<bool>& stop) {
  Server(link, controller, faults, options).run(stop);
}

}  // namespace trajlab
