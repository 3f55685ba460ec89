#include "transport/stream_driver.h"

#include "transport/link_address.h"
#include "transport/link_open.h"

namespace trajlab {

namespace {

// The options a session on `address` runs with: a serial line's byte rate allowed for (a start
// bit, 8 data bits, a parity bit when there is one, a stop bit).
HostOptions optionsFor(const std::string& address, HostOptions options) {
  if (const LinkAddress parsed = parseLinkAddress(address); parsed.kind == LinkKind::Serial)
    options.linkBytesPerS = parsed.baud / (parsed.parity == Parity::None ? 10.0 : 11.0);
  return options;
}

}  // namespace

StreamDriver::StreamDriver(const std::string& address, HostOptions options, int connectTimeoutMs)
    : options_(optionsFor(address, options)) {
  // The link, then who is on it.
  link_ = openLink(address, connectTimeoutMs);
  frames_ = std::make_unique<FrameLink>(*link_);
  hello_ = requestHello(*frames_);
}

StreamDriver::~StreamDriver() {
  frames_.reset();
  link_->close();
}

void StreamDriver::requireMode(StreamMode mode) const {
  requireStreamMode(hello_, mode, name());
}

StreamReport StreamDriver::stream(const StreamJob& job,
                                  const std::function<void(const StreamProgress&)>& onProgress,
                                  const std::atomic<int>* stopRequests) {
  HostSession session(job, hello_, options_, hostClockMs());
  StreamReport report;
  try {
    requireMode(job.config.mode);
    report = runSession(*frames_, session, onProgress, stopRequests);
  } catch (const std::exception& e) {  // the host's own error: the report says it
    report = session.report();
    report.ok = false;
    report.error = e.what();
  }
  // Where the session ended, whenever the last progress was.
  if (onProgress) onProgress(session.progress());
  return report;
}

void StreamDriver::drain() {
  frames_->receive(0);
}

}  // namespace trajlab
