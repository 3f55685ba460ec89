#include "host/host_loop.h"

#include <chrono>

#include "common/error.h"

namespace trajlab {

std::int64_t hostClockMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

std::vector<Frame> FrameLink::receive(int waitMs) {
  decoder_.feed(link_.read(waitMs));
  std::vector<Frame> frames;
  while (std::optional<DecodedItem> item = decoder_.next()) {
    if (auto* frame = std::get_if<Frame>(&*item)) {
      frames.push_back(std::move(*frame));
    } else {
      ++rejected_;
    }
  }
  return frames;
}

void FrameLink::send(const std::vector<Frame>& frames) {
  std::vector<std::uint8_t> bytes;
  for (const Frame& frame : frames) {
    const std::vector<std::uint8_t> encoded = encodeFrame(frame);
    bytes.insert(bytes.end(), encoded.begin(), encoded.end());
  }
  if (!bytes.empty()) link_.write(bytes);
}

namespace {

// Whether `frame` is a controller's word that it serves another host.
bool isAnotherHostServed(const Frame& frame) {
  try {
    return frame.type == MessageType::Nak && decodeNak(frame.payload) == kAnotherHostServed;
  } catch (const Error&) {
    return false;  // a bad NAK before HELLO: not the controller's word
  }
}

// HEARTBEATs until a HELLO comes (requestHello without its LinkClosed message).
Hello awaitHello(FrameLink& link, int timeoutMs) {
  const std::int64_t start = hostClockMs();
  std::int64_t nextHeartbeat = start;
  while (hostClockMs() - start < timeoutMs) {
    if (hostClockMs() >= nextHeartbeat) {
      link.send({{MessageType::Heartbeat, 0, encodePayload(Heartbeat{0})}});
      nextHeartbeat += 100;
    }
    for (const Frame& frame : link.receive(20)) {
      if (isAnotherHostServed(frame))
        throw Error("the controller on " + link.link().name() +
                    " turned this host away: it serves one host at a time (is another host "
                    "connected?)");
      if (frame.type != MessageType::Hello) continue;
      try {
        return decodeHello(frame.payload);
      } catch (const Error& e) {
        throw Error("refused the HELLO of the controller on " + link.link().name() + ": " +
                    e.what());
      }
    }
  }
  throw Error("no HELLO from " + link.link().name() + " within " + fmt(timeoutMs / 1000.0) +
              " s: is a TrajLab controller there?");
}

}  // namespace

Hello requestHello(FrameLink& link, int timeoutMs) {
  try {
    return awaitHello(link, timeoutMs);
  } catch (const LinkClosed& e) {
    throw Error("no HELLO from " + link.link().name() + " before the link closed (" + e.what() +
                "): is a TrajLab controller there?");
  }
}

StreamReport runSession(FrameLink& link, HostSession& session,
                        const std::function<void(const StreamProgress&)>& onProgress,
                        const std::atomic<int>* stopRequests) {
  std::int64_t nextProgress = hostClockMs();
  int stopsSeen = 0;
  while (!session.finished()) {
    // The user's stops: the first a STOP, the next an ESTOP.
    const int stops = stopRequests ? stopRequests->load() : 0;
    if (stops > stopsSeen) {
      stopsSeen = stops;
      if (stops == 1) {
        session.requestStop();
      } else {
        session.requestEstop();
      }
    }
    try {
      link.send(session.poll(hostClockMs()));
      for (const Frame& frame : link.receive(2)) session.receive(frame, hostClockMs());
    } catch (const LinkClosed& e) {
      session.linkLost(std::string("link lost: ") + e.what(), hostClockMs());
    }
    // A third ends the session at once, once its ESTOP went out.
    if (stopsSeen >= 3) session.abandon(hostClockMs());
    if (onProgress && hostClockMs() >= nextProgress) {
      onProgress(session.progress());
      nextProgress += 100;
    }
  }
  if (onProgress) onProgress(session.progress());
  return session.report();
}

}  // namespace trajlab
