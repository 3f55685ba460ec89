// What a host takes from a controller is the message table's (link/message_table.h): a frame of
// a message only a host sends (a line that echoes the host's frames, a confused peer) used to be
// ignored; it now ends the session, naming the message and what a host takes.

#include <gtest/gtest.h>

#include "emulator/controller.h"
#include "host/host_session.h"
#include "host/stream_job.h"
#include "scenario/scenario.h"

namespace trajlab {
namespace {

TEST(HostSessionMessages, AMessageOnlyAHostSendsEndsTheSession) {
  const Hello hardware = emulatedHardware();
  const StreamJob job = makeStreamJob(paperExample(), {}, hardware);
  for (const MessageDescriptor& m : kMessages) {
    if (m.direction != MessageDirection::HostToController) continue;
    SCOPED_TRACE(std::string(m.name));
    HostSession session(job, hardware, {}, 0);
    session.poll(0);
    const std::size_t size = m.size.fixed + m.size.entry;
    session.receive({m.type, 1, std::vector<std::uint8_t>(size, 0)}, 5);
    ASSERT_TRUE(session.finished());
    EXPECT_FALSE(session.report().ok);
    EXPECT_EQ(session.report().error,
              "the controller sent " + std::string(m.name) + " (type " +
                  typeByteText(static_cast<std::uint8_t>(m.type)) +
                  "), a message only a host sends: a host takes only a controller's messages "
                  "(HELLO, STATUS, ACK, NAK, HEARTBEAT)");
  }
}

TEST(HostSessionMessages, AControllersMessagesKeepTheSessionGoing) {
  const Hello hardware = emulatedHardware();
  const StreamJob job = makeStreamJob(paperExample(), {}, hardware);
  HostSession session(job, hardware, {}, 0);
  session.poll(0);
  session.receive({MessageType::Heartbeat, 0, std::vector<std::uint8_t>(4, 0)}, 5);
  session.receive({MessageType::Hello, 0, encodePayload(hardware)}, 6);
  EXPECT_FALSE(session.finished()) << session.report().error;
}

// A NAK names the number the controller expects, not the refused frame's (spec, ACK/NAK): a
// refused CONFIG is named as such, with its own number.
TEST(HostSessionMessages, ARefusedConfigIsNamedWithItsOwnNumber) {
  const Hello hardware = emulatedHardware();
  const StreamJob job = makeStreamJob(paperExample(), {}, hardware);
  HostSession session(job, hardware, {}, 0);
  const std::vector<Frame> out = session.poll(0);
  ASSERT_EQ(out.size(), 1u);
  ASSERT_EQ(out[0].type, MessageType::Config);
  session.receive({MessageType::Nak, 0, encodePayload(Nak{57, NakReason::BadPayload, 4096})}, 5);
  ASSERT_TRUE(session.finished());
  EXPECT_EQ(session.report().error,
            "the controller refused CONFIG 0: BadPayload (its log says why)");
}

}  // namespace
}  // namespace trajlab
