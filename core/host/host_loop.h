#pragma once
// The host on a real link: HELLO first, then a HostSession driven by a steady clock until it
// finishes — frames in as they arrive, frames out as the session gives them, progress every
// 100 ms. The CLI runs it on its main thread, the window on a worker thread.

#include <atomic>
#include <functional>

#include "host/host_session.h"
#include "link/byte_link.h"
#include "link/frame.h"

namespace trajlab {

// A link with the frame codec on it.
class FrameLink {
 public:
  explicit FrameLink(ByteLink& link) : link_(link) {}
  ByteLink& link() { return link_; }
  // The frames that arrived within `waitMs` [ms] (rejected bytes are counted, not returned).
  // Throws LinkClosed.
  std::vector<Frame> receive(int waitMs);
  // Sends `frames` in order. Throws LinkClosed.
  void send(const std::vector<Frame>& frames);
  long rejected() const { return rejected_; }  // malformed frames received

 private:
  ByteLink& link_;
  FrameDecoder decoder_;
  long rejected_ = 0;
};

// Asks the controller who it is: a HEARTBEAT every 100 ms until a HELLO comes. Throws Error "no
// HELLO from tcp://127.0.0.1:4000 within 3 s", "no HELLO from … before the link closed (link …
// closed by the peer): is a TrajLab controller there?", "the controller on … turned this host away:
// it serves one host at a time …" (only when it said so: kAnotherHostServed), for a HELLO of
// another protocol version and for one that breaks the spec's rules ("refused the HELLO of the
// controller on …: HELLO: buffer_capacity = 0, must be at least 1 entry").
Hello requestHello(FrameLink& link, int timeoutMs = 3000);

// The clock runSession drives a session with [ms]: the steady clock. A session runSession runs
// is made at hostClockMs().
std::int64_t hostClockMs();

// Runs `session` until it finishes and returns its report. `onProgress` (may be empty) is called
// every 100 ms. `stopRequests` (may be null): 1 asks for STOP, 2 for ESTOP, 3 or more ends the
// session at once (HostSession::abandon), whatever the controller does.
StreamReport runSession(FrameLink& link, HostSession& session,
                        const std::function<void(const StreamProgress&)>& onProgress,
                        const std::atomic<int>* stopRequests);

}  // namespace trajlab
