// Serial links over a pseudo-terminal: the host opens the slave path with SerialLink (openLink),
// the controller side is the listener's PtyMasterLink; bytes both ways, the bytes a terminal might
// eat (0x00, 0xFF, XON, XOFF, CR, LF), the open errors and the master's end.

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>

#include "link_checks.h"
#include "qt_messages.h"
#include "support/error_of.h"
#include "transport/link_listener.h"
#include "transport/link_open.h"
#include "transport/serial_link.h"
#include "transport/serial_ports.h"

namespace trajlab {
namespace {

class SerialLinkTest : public QtQuietTest {};

// A host on a pty's slave and the listener's link over the master.
struct OverPty {
  explicit OverPty(const std::string& options = "")
      : host(openLink("serial:" + listener.address() + options, kTestDeadlineMs)),
        controller(listener.accept(0)) {}
  Listener listener = Listener::openPty();
  std::unique_ptr<ByteLink> host;
  std::unique_ptr<ByteLink> controller;
};

const Bytes kTerminalBytes = {0x00, 0xFF, 0x11, 0x13, '\r', '\n', 0x03, 0x04, 0x1A, 0x7F};

TEST_F(SerialLinkTest, PtyAddressAndNames) {
  OverPty link;
  ASSERT_NE(link.controller, nullptr);
  EXPECT_TRUE(std::regex_match(link.listener.address(), std::regex("/dev/pts/[0-9]+")))
      << link.listener.address();
  EXPECT_EQ(link.host->name(), "serial:" + link.listener.address() + "@500000");
  EXPECT_EQ(link.controller->name(), "pty " + link.listener.address());
}

TEST_F(SerialLinkTest, TerminalBytesPassIntactBothWays) {
  OverPty link;
  ASSERT_NE(link.controller, nullptr);
  link.host->write(kTerminalBytes);
  EXPECT_EQ(readCount(*link.controller, kTerminalBytes.size()), kTerminalBytes);
  link.controller->write(kTerminalBytes);
  EXPECT_EQ(readCount(*link.host, kTerminalBytes.size()), kTerminalBytes);
}

TEST_F(SerialLinkTest, EveryByteValueBothWays) {
  OverPty link("@9600");
  ASSERT_NE(link.controller, nullptr);
  EXPECT_EQ(link.host->name(), "serial:" + link.listener.address() + "@9600");
  const Bytes bytes = allByteValues();
  link.host->write(bytes);
  EXPECT_EQ(readCount(*link.controller, bytes.size()), bytes);
  link.controller->write(bytes);
  EXPECT_EQ(readCount(*link.host, bytes.size()), bytes);
}

TEST_F(SerialLinkTest, BurstLargerThanThePtyBuffersBothWays) {
  OverPty link;
  ASSERT_NE(link.controller, nullptr);
  const Bytes bytes = burst(50'000);
  link.host->write(bytes);
  EXPECT_EQ(readCount(*link.controller, bytes.size(), link.host.get()), bytes);
  link.controller->write(bytes);
  EXPECT_EQ(readCount(*link.host, bytes.size(), link.controller.get()), bytes);
}

// Linux's pty driver forces 8 data bits without parity; QSerialPort sees the setting not taken.
TEST_F(SerialLinkTest, PtyTakesNoParity) {
  const Listener listener = Listener::openPty();
  const std::string address = "serial:" + listener.address() + "@9600,even";
  EXPECT_EQ(errorOf([&] { openLink(address, kTestDeadlineMs); }),
            "cannot open " + address + ": parity even: Invalid argument");
  // The failed open let the device go.
  EXPECT_NE(openLink("serial:" + listener.address(), kTestDeadlineMs), nullptr);
}

TEST_F(SerialLinkTest, MissingDevice) {
  EXPECT_EQ(errorOf([] { openLink("serial:/dev/trajlab-no-such-tty", kTestDeadlineMs); }),
            "cannot open serial:/dev/trajlab-no-such-tty@500000: No such file or directory");
}

// QSerialPort locks the device (a lock file): a second open fails, even for root.
TEST_F(SerialLinkTest, SecondOpenOfTheSameDevice) {
  OverPty link;
  const std::string address = "serial:" + link.listener.address();
  EXPECT_EQ(errorOf([&] { openLink(address, kTestDeadlineMs); }),
            "cannot open " + address +
                "@500000: Permission error while locking the device (in use by another program, "
                "or no permission)");
  // Once the first is closed the device opens again.
  link.host->close();
  EXPECT_NE(openLink(address, kTestDeadlineMs), nullptr);
}

TEST_F(SerialLinkTest, ListenerHandsOutOneMasterLinkAtATime) {
  OverPty link;
  ASSERT_NE(link.controller, nullptr);
  EXPECT_EQ(link.listener.accept(0), nullptr);
  link.controller->close();
  const auto again = link.listener.accept(0);
  ASSERT_NE(again, nullptr);
  link.host->write(Bytes{0x42});
  EXPECT_EQ(readCount(*again, 1), Bytes{0x42});
  again->write(Bytes{0x43});
  EXPECT_EQ(readCount(*link.host, 1), Bytes{0x43});
  EXPECT_EQ(errorOf([&] { link.controller->read(0); }),
            "link pty " + link.listener.address() + " is closed");
}

TEST_F(SerialLinkTest, HostSeesLinkClosedWhenThePtyGoes) {
  OverPty link;
  ASSERT_NE(link.controller, nullptr);
  const std::string name = link.host->name();
  link.controller->write(Bytes{'b', 'y', 'e'});
  ASSERT_EQ(readCount(*link.host, 3), (Bytes{'b', 'y', 'e'}));
  link.controller.reset();
  link.listener = Listener::listenTcp();  // the pty's last holder lets go: master and slave close
  EXPECT_EQ(readUntilClosed(*link.host),
            "link " + name +
                " closed: read error (the device is gone, or the other side of the pseudo-terminal "
                "closed)");
}

TEST_F(SerialLinkTest, CallsAfterCloseThrowAndCloseTwiceIsHarmless) {
  OverPty link;
  link.host->close();
  link.host->close();
  const std::string closed = "link " + link.host->name() + " is closed";
  EXPECT_EQ(errorOf([&] { link.host->read(0); }), closed);
  EXPECT_EQ(errorOf([&] { link.host->write(Bytes{1}); }), closed);
}

TEST_F(SerialLinkTest, ReadWithoutBytesGivesNothing) {
  OverPty link;
  ASSERT_NE(link.controller, nullptr);
  EXPECT_EQ(link.host->read(0), Bytes{});
  EXPECT_EQ(link.host->read(10), Bytes{});
  EXPECT_EQ(link.controller->read(0), Bytes{});
  EXPECT_EQ(link.controller->read(10), Bytes{});
}

// The ports listed are sorted device paths, each once; a pseudo-terminal is not among them (the
// window lets the user type its path).
TEST_F(SerialLinkTest, AvailablePortsAreSortedPathsWithoutPtys) {
  const Listener listener = Listener::openPty();
  const std::vector<std::string> ports = availableSerialPorts();
  EXPECT_TRUE(std::is_sorted(ports.begin(), ports.end()));
  EXPECT_EQ(std::adjacent_find(ports.begin(), ports.end()), ports.end());
  for (const std::string& port : ports) EXPECT_EQ(port.rfind("/dev/", 0), 0u) << port;
  EXPECT_EQ(std::find(ports.begin(), ports.end(), listener.address()), ports.end());
}

}  // namespace
}  // namespace trajlab
