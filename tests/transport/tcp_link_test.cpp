// TCP links over loopback: a host (openLink / connectTcp) and the controller side (Listener) in
// one thread, bytes both ways, a burst, the refused and closed cases, one host at a time.

#include <gtest/gtest.h>

#include <regex>

#include "link_checks.h"
#include "qt_messages.h"
#include "support/error_of.h"
#include "transport/link_listener.h"
#include "transport/link_open.h"
#include "transport/tcp_link.h"

namespace trajlab {
namespace {

class TcpLinkTest : public QtQuietTest {};

// Reads `turnedAway` until it closes while the controller keeps reading `served` (the calls that
// turn other hosts away): the message, "" if it did not close.
std::string closedWhileServed(ByteLink& turnedAway, ByteLink& served) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(kTestDeadlineMs);
  while (std::chrono::steady_clock::now() < deadline) {
    served.read(0);
    try {
      turnedAway.read(10);
    } catch (const LinkClosed& closed) {
      return closed.what();
    }
  }
  return "";
}

// A host connected to a listener and the listener's link for it.
struct Connected {
  Listener listener = Listener::listenTcp();
  std::unique_ptr<ByteLink> host = openLink(listener.address(), kTestDeadlineMs);
  std::unique_ptr<ByteLink> controller = listener.accept(kTestDeadlineMs);
};

TEST_F(TcpLinkTest, ListenerAddressHasTheRealPort) {
  const Listener listener = Listener::listenTcp("tcp://127.0.0.1:0");
  EXPECT_TRUE(std::regex_match(listener.address(), std::regex("tcp://127\\.0\\.0\\.1:[1-9][0-9]*")))
      << listener.address();
  const Listener local = Listener::listenTcp("tcp://localhost:0");
  EXPECT_EQ(local.address().rfind("tcp://127.0.0.1:", 0), 0u) << local.address();
}

TEST_F(TcpLinkTest, ListenErrors) {
  const Listener taken = Listener::listenTcp();
  const std::string address = taken.address();
  EXPECT_EQ(errorOf([&] { Listener::listenTcp(address); }),
            "cannot listen on " + address + ": The bound address is already in use");
  EXPECT_EQ(errorOf([] { Listener::listenTcp("tcp://ctl.example:0"); }),
            "cannot listen on tcp://ctl.example:0: host \"ctl.example\" must be localhost or an IP "
            "address");
  EXPECT_EQ(errorOf([] { Listener::listenTcp("serial:/dev/ttyS0"); }),
            "cannot listen on serial:/dev/ttyS0@500000: a listener takes tcp://HOST:PORT (or opens "
            "a pseudo-terminal)");
  EXPECT_EQ(errorOf([] { Listener::listenTcp("tcp://127.0.0.1"); }),
            "link address \"tcp://127.0.0.1\" has no port: write tcp://HOST:PORT");
}

TEST_F(TcpLinkTest, EveryByteValueBothWays) {
  Connected link;
  ASSERT_NE(link.controller, nullptr);
  EXPECT_EQ(link.host->name(), link.listener.address());
  EXPECT_TRUE(
      std::regex_match(link.controller->name(), std::regex("tcp://127\\.0\\.0\\.1:[0-9]+")));

  const Bytes bytes = allByteValues();
  link.host->write(bytes);
  EXPECT_EQ(readCount(*link.controller, bytes.size()), bytes);
  link.controller->write(bytes);
  EXPECT_EQ(readCount(*link.host, bytes.size()), bytes);
}

TEST_F(TcpLinkTest, HundredKilobyteBurstBothWays) {
  Connected link;
  ASSERT_NE(link.controller, nullptr);
  const Bytes bytes = burst(100'000);
  link.host->write(bytes);
  EXPECT_EQ(readCount(*link.controller, bytes.size(), link.host.get()), bytes);
  link.controller->write(bytes);
  EXPECT_EQ(readCount(*link.host, bytes.size(), link.controller.get()), bytes);
}

TEST_F(TcpLinkTest, ReadWithoutBytesGivesNothing) {
  Connected link;
  ASSERT_NE(link.controller, nullptr);
  EXPECT_EQ(link.host->read(0), Bytes{});
  EXPECT_EQ(link.controller->read(10), Bytes{});
  link.host->write(Bytes{});
  EXPECT_EQ(link.controller->read(0), Bytes{});
}

TEST_F(TcpLinkTest, ConnectRefused) {
  std::string address;
  {
    const Listener closedAgain = Listener::listenTcp();
    address = closedAgain.address();
  }
  EXPECT_EQ(errorOf([&] { openLink(address, kTestDeadlineMs); }),
            "cannot connect to " + address + ": Connection refused");
}

TEST_F(TcpLinkTest, ConnectByHostName) {
  Listener listener = Listener::listenTcp();
  const std::string port = listener.address().substr(listener.address().rfind(':') + 1);
  const auto host = openLink("tcp://localhost:" + port, kTestDeadlineMs);
  EXPECT_EQ(host->name(), "tcp://localhost:" + port);
  const auto controller = listener.accept(kTestDeadlineMs);
  ASSERT_NE(controller, nullptr);
  host->write(Bytes{1, 2, 3});
  EXPECT_EQ(readCount(*controller, 3), (Bytes{1, 2, 3}));
}

TEST_F(TcpLinkTest, PeerCloseGivesTheLastBytesThenLinkClosed) {
  Connected link;
  ASSERT_NE(link.controller, nullptr);
  link.controller->write(Bytes{'b', 'y', 'e'});
  link.controller->close();
  Bytes before;
  EXPECT_EQ(readUntilClosed(*link.host, &before),
            "link " + link.listener.address() + " closed by the peer");
  EXPECT_EQ(before, (Bytes{'b', 'y', 'e'}));
  EXPECT_THROW(link.host->write(Bytes{1}), LinkClosed);
  EXPECT_THROW(link.host->read(0), LinkClosed);
}

TEST_F(TcpLinkTest, HostCloseIsSeenByTheController) {
  Connected link;
  ASSERT_NE(link.controller, nullptr);
  link.host->close();
  EXPECT_EQ(readUntilClosed(*link.controller),
            "link " + link.controller->name() + " closed by the peer");
}

TEST_F(TcpLinkTest, CallsAfterCloseThrowAndCloseTwiceIsHarmless) {
  Connected link;
  ASSERT_NE(link.controller, nullptr);
  link.host->close();
  link.host->close();
  const std::string closed = "link " + link.listener.address() + " is closed";
  EXPECT_EQ(errorOf([&] { link.host->read(0); }), closed);
  EXPECT_EQ(errorOf([&] { link.host->write(Bytes{1}); }), closed);
}

TEST_F(TcpLinkTest, SecondHostIsClosedWhileOneIsConnected) {
  Connected first;
  ASSERT_NE(first.controller, nullptr);
  const auto second = openLink(first.listener.address(), kTestDeadlineMs);
  EXPECT_EQ(first.listener.accept(10), nullptr);  // turns the second host away
  EXPECT_EQ(closedWhileServed(*second, *first.controller),
            "link " + first.listener.address() + " closed by the peer");

  // The first host is still served.
  first.host->write(Bytes{7});
  EXPECT_EQ(readCount(*first.controller, 1), Bytes{7});

  // A host that connects while the first link is in use is turned away by that link's reads.
  const auto third = openLink(first.listener.address(), kTestDeadlineMs);
  EXPECT_EQ(closedWhileServed(*third, *first.controller),
            "link " + first.listener.address() + " closed by the peer");

  // Once the first link is closed, the next host is accepted.
  first.controller->close();
  const auto fourth = openLink(first.listener.address(), kTestDeadlineMs);
  const auto served = first.listener.accept(kTestDeadlineMs);
  ASSERT_NE(served, nullptr);
  fourth->write(Bytes{9});
  EXPECT_EQ(readCount(*served, 1), Bytes{9});
}

TEST_F(TcpLinkTest, ALinkWhosePeerLeftFreesTheListener) {
  Connected link;
  ASSERT_NE(link.controller, nullptr);
  link.host->close();
  EXPECT_NE(readUntilClosed(*link.controller), "");
  const auto next = openLink(link.listener.address(), kTestDeadlineMs);
  EXPECT_NE(link.listener.accept(kTestDeadlineMs), nullptr);
}

TEST_F(TcpLinkTest, AcceptTimesOutWithNobody) {
  Listener listener = Listener::listenTcp();
  EXPECT_EQ(listener.accept(10), nullptr);
}

}  // namespace
}  // namespace trajlab
