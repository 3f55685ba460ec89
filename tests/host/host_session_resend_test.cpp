// The host's resends as the spec counts them ("Sequence numbers and resending"): after a round
// trip is measured the resend timeout is srtt + 4·rttvar, doubled after each timeout but never
// beyond its maximum (200 ms); resends are counted per frame, and the oldest frame timing out
// after its 10th resend is a lost link, named with the frame.

#include <gtest/gtest.h>

#include <vector>

#include "host/host_session.h"
#include "support/paper_job.h"

namespace trajlab {
namespace {

TEST(HostSessionResend, TheDoubledTimeoutStopsAtItsMaximumAndTheTenthResendIsTheLast) {
  const Hello hardware = emulatedHardware();
  HostSession session(paperJob(), hardware, {}, 0);
  ASSERT_EQ(session.poll(0).size(), 1u);  // CONFIG 0
  // A round trip of 10 ms: the timeout becomes 10 + 4 · 5 = 30 ms.
  session.receive({MessageType::Ack, 0, encodePayload(Ack{0, hardware.bufferCapacity})}, 10);
  std::vector<std::int64_t> resentAt;
  bool sentOnce = false;
  for (std::int64_t now = 10; now <= 3000 && !session.finished(); ++now) {
    for (const Frame& frame : session.poll(now)) {
      if (frame.type != MessageType::Ticks || frame.sequence != 1) continue;
      if (sentOnce) resentAt.push_back(now);
      sentOnce = true;
    }
  }
  // Timeouts of 30, 60, 120, then 200 ms (the maximum) each time after.
  EXPECT_EQ(resentAt,
            (std::vector<std::int64_t>{40, 100, 220, 420, 620, 820, 1020, 1220, 1420, 1620}));
  ASSERT_TRUE(session.finished());
  EXPECT_EQ(session.report().error, "link lost: TICKS 1 unacknowledged after 10 resends");
  EXPECT_DOUBLE_EQ(session.report().durationS, 1.82);
}

}  // namespace
}  // namespace trajlab
