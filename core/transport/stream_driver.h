#pragma once
// The host side of streaming, as the CLI (`trajlab-cli stream`) and the window's Controller dock
// both drive it: a link opened by its address, the controller's HELLO, then sessions on that link
// (one for the CLI, one per Stream for the window), each with the same HostOptions — a serial
// line's byte rate allowed for in the resend timeout and the deadlines — and the same report.
//
//   StreamDriver driver(address, options, connectTimeoutMs);
//   const StreamJob job = makeStreamJob(scenario, settings, driver.hello());
//   const StreamReport report = driver.stream(job, onProgress, &stopRequests);
//
// Threads: the driver owns its link, which belongs to the thread that made it (link_open.h).

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "host/host_loop.h"
#include "host/host_options.h"
#include "host/host_session.h"
#include "host/stream_job.h"
#include "link/byte_link.h"
#include "link/messages.h"

namespace trajlab {

class StreamDriver {
 public:
  // Opens `address` (link_open.h; a TCP connection waits up to `connectTimeoutMs` [ms]) and asks
  // for the HELLO. `options` as given, but for a serial address, whose line carries baud / 10
  // bytes a second (baud / 11 with a parity bit): its linkBytesPerS. Throws the address's, the
  // link's or requestHello's Error.
  StreamDriver(const std::string& address, HostOptions options, int connectTimeoutMs);
  // Closes the link.
  ~StreamDriver();
  StreamDriver(const StreamDriver&) = delete;
  StreamDriver& operator=(const StreamDriver&) = delete;

  const Hello& hello() const { return hello_; }            // what the controller announced
  const HostOptions& options() const { return options_; }  // what every session runs with
  std::string name() const { return link_->name(); }       // the link as core writes it

  // Throws Error unless the controller runs `mode`, naming it and the link (requireStreamMode):
  // asked before a job is made, so that nothing is sent.
  void requireMode(StreamMode mode) const;

  // Streams `job` in a new session until it finishes (host_loop.h's runSession: `onProgress`
  // every 100 ms and once more with where the session ended, may be empty; `stopRequests` 1 STOP, 2
  // ESTOP, 3 the end, may be null). An error of the host itself (not the link's closing, which the
  // session reports) ends the report as not ok with its message; so does a job of a mode the
  // controller does not run (requireMode), before any frame.
  StreamReport stream(const StreamJob& job,
                      const std::function<void(const StreamProgress&)>& onProgress,
                      const std::atomic<int>* stopRequests);
  // Reads and drops what the controller sent between sessions (STATUS, HEARTBEAT). Throws
  // LinkClosed when the link has gone.
  void drain();

 private:
  std::unique_ptr<ByteLink> link_;
  std::unique_ptr<FrameLink> frames_;
  HostOptions options_;
  Hello hello_;
};

}  // namespace trajlab
