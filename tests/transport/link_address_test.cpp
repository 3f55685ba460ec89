// Link addresses: every good form and its canonical text, and every bad form's exact message,
// including a huge and a binary value (shown short and printable).

#include "transport/link_address.h"

#include <gtest/gtest.h>

#include "support/error_of.h"

namespace trajlab {
namespace {

std::string errorFor(const std::string& text, AddressUse use = AddressUse::Connect) {
  return errorOf([&] { parseLinkAddress(text, use); });
}

LinkAddress tcp(const std::string& host, std::uint16_t port) {
  LinkAddress address;
  address.host = host;
  address.port = port;
  return address;
}

LinkAddress serial(const std::string& device, int baud = kDefaultBaud, Parity parity = Parity::None,
                   FlowControl flow = FlowControl::None) {
  LinkAddress address;
  address.kind = LinkKind::Serial;
  address.device = device;
  address.baud = baud;
  address.parity = parity;
  address.flow = flow;
  return address;
}

// --- Good forms ---

TEST(LinkAddress, TcpForms) {
  EXPECT_EQ(parseLinkAddress("tcp://127.0.0.1:4000"), tcp("127.0.0.1", 4000));
  EXPECT_EQ(parseLinkAddress("tcp://localhost:1"), tcp("localhost", 1));
  EXPECT_EQ(parseLinkAddress("tcp://ctl-7.lab_net.example:65535"),
            tcp("ctl-7.lab_net.example", 65535));
  EXPECT_EQ(parseLinkAddress("tcp://[::1]:4000"), tcp("::1", 4000));
  EXPECT_EQ(parseLinkAddress("tcp://[fe80::1:2]:4000"), tcp("fe80::1:2", 4000));
  EXPECT_EQ(parseLinkAddress("TCP://h:04000"), tcp("h", 4000));
  EXPECT_EQ(parseLinkAddress("tcp://127.0.0.1:0", AddressUse::Listen), tcp("127.0.0.1", 0));
}

TEST(LinkAddress, SerialForms) {
  EXPECT_EQ(parseLinkAddress("serial:/dev/ttyUSB0"), serial("/dev/ttyUSB0"));
  EXPECT_EQ(parseLinkAddress("serial:/dev/pts/3@9600"), serial("/dev/pts/3", 9600));
  EXPECT_EQ(parseLinkAddress("serial:/dev/ttyS0@50"), serial("/dev/ttyS0", 50));
  EXPECT_EQ(parseLinkAddress("serial:/dev/ttyS0@4000000"), serial("/dev/ttyS0", 4000000));
  EXPECT_EQ(parseLinkAddress("serial:/dev/x@9600,even"), serial("/dev/x", 9600, Parity::Even));
  EXPECT_EQ(parseLinkAddress("serial:/dev/x,ODD"), serial("/dev/x", kDefaultBaud, Parity::Odd));
  EXPECT_EQ(parseLinkAddress("serial:/dev/x,rtscts"),
            serial("/dev/x", kDefaultBaud, Parity::None, FlowControl::RtsCts));
  EXPECT_EQ(parseLinkAddress("serial:/dev/x@19200,odd,xonxoff"),
            serial("/dev/x", 19200, Parity::Odd, FlowControl::XonXoff));
  EXPECT_EQ(parseLinkAddress("serial:/dev/x@19200,none,none"), serial("/dev/x", 19200));
  EXPECT_EQ(parseLinkAddress("serial:/dev/serial/by-path/pci-0000:00:14.0-usb-0:1:1.0-port0"),
            serial("/dev/serial/by-path/pci-0000:00:14.0-usb-0:1:1.0-port0"));
}

TEST(LinkAddress, CanonicalTextParsesBackToTheSameAddress) {
  const std::vector<std::pair<std::string, std::string>> forms = {
      {"tcp://127.0.0.1:4000", "tcp://127.0.0.1:4000"},
      {"TCP://h:04000", "tcp://h:4000"},
      {"tcp://[::1]:4000", "tcp://[::1]:4000"},
      {"serial:/dev/pts/3", "serial:/dev/pts/3@500000"},
      {"serial:/dev/x@9600,EVEN", "serial:/dev/x@9600,even"},
      {"serial:/dev/x@115200", "serial:/dev/x@115200"},
      {"serial:/dev/x,rtscts", "serial:/dev/x@500000,rtscts"},
      {"serial:/dev/x@19200,odd,xonxoff", "serial:/dev/x@19200,odd,xonxoff"},
      {"serial:/dev/x@19200,none,none", "serial:/dev/x@19200"},
  };
  for (const auto& [typed, canonical] : forms) {
    const LinkAddress address = parseLinkAddress(typed);
    EXPECT_EQ(address.text(), canonical) << typed;
    EXPECT_EQ(parseLinkAddress(address.text()), address) << typed;
  }
}

// --- Bad forms: each message exactly ---

TEST(LinkAddress, SchemeErrors) {
  EXPECT_EQ(errorFor(""),
            "link address \"\" is empty: write tcp://HOST:PORT or serial:DEVICE[@BAUD]");
  EXPECT_EQ(errorFor("udp://x:1"),
            "link address \"udp://x:1\": unknown scheme \"udp\" (known: tcp://HOST:PORT, "
            "serial:DEVICE[@BAUD])");
  EXPECT_EQ(errorFor("/dev/ttyUSB0"),
            "link address \"/dev/ttyUSB0\" has no scheme (known: tcp://HOST:PORT, "
            "serial:DEVICE[@BAUD])");
  EXPECT_EQ(errorFor("localhost:4000"),
            "link address \"localhost:4000\": unknown scheme \"localhost\" (known: "
            "tcp://HOST:PORT, serial:DEVICE[@BAUD])");
  EXPECT_EQ(errorFor("tcp:localhost:4000"),
            "link address \"tcp:localhost:4000\" lacks the \"//\": write tcp://HOST:PORT");
}

TEST(LinkAddress, TcpErrors) {
  EXPECT_EQ(errorFor("tcp://localhost"),
            "link address \"tcp://localhost\" has no port: write tcp://HOST:PORT");
  EXPECT_EQ(errorFor("tcp://localhost:"),
            "link address \"tcp://localhost:\" has no port: write tcp://HOST:PORT");
  EXPECT_EQ(errorFor("tcp://:4000"),
            "link address \"tcp://:4000\" has no host: write tcp://HOST:PORT");
  EXPECT_EQ(errorFor("tcp://"), "link address \"tcp://\" has no port: write tcp://HOST:PORT");
  EXPECT_EQ(errorFor("tcp://h:65536"),
            "link address \"tcp://h:65536\": port \"65536\" must be an integer from 1 to 65535");
  EXPECT_EQ(errorFor("tcp://h:-1"),
            "link address \"tcp://h:-1\": port \"-1\" must be an integer from 1 to 65535");
  EXPECT_EQ(errorFor("tcp://h:40x"),
            "link address \"tcp://h:40x\": port \"40x\" must be an integer from 1 to 65535");
  EXPECT_EQ(errorFor("tcp://h:4000/x"),
            "link address \"tcp://h:4000/x\": port \"4000/x\" must be an integer from 1 to 65535");
  EXPECT_EQ(errorFor("tcp://h:0"),
            "link address \"tcp://h:0\": port \"0\" must be an integer from 1 to 65535 (0 is only "
            "for listening)");
  EXPECT_EQ(errorFor("tcp://h:x", AddressUse::Listen),
            "link address \"tcp://h:x\": port \"x\" must be an integer from 0 to 65535");
  EXPECT_EQ(errorFor("tcp://a b:1"),
            "link address \"tcp://a b:1\": host \"a b\" is not a host name or an IP address");
  EXPECT_EQ(errorFor("tcp://::1:4000"),
            "link address \"tcp://::1:4000\": IPv6 host \"::1\" must be in brackets: write "
            "tcp://[IPV6]:PORT");
  EXPECT_EQ(errorFor("tcp://[::1:4000"),
            "link address \"tcp://[::1:4000\": \"[\" has no \"]\": write tcp://[IPV6]:PORT");
  EXPECT_EQ(errorFor("tcp://[zz]:4000"),
            "link address \"tcp://[zz]:4000\": host \"[zz]\" is not an IPv6 address");
  EXPECT_EQ(errorFor("tcp://[::1]"),
            "link address \"tcp://[::1]\" has no port: write tcp://HOST:PORT");
  EXPECT_EQ(errorFor("tcp://[::1]x4000"),
            "link address \"tcp://[::1]x4000\": \"x4000\" where \":PORT\" belongs: write "
            "tcp://HOST:PORT");
}

TEST(LinkAddress, SerialErrors) {
  EXPECT_EQ(errorFor("serial:/dev/ttyS0@12x"),
            "link address \"serial:/dev/ttyS0@12x\": baud \"12x\" must be an integer from 50 to "
            "4000000");
  EXPECT_EQ(errorFor("serial:/dev/ttyS0@49"),
            "link address \"serial:/dev/ttyS0@49\": baud \"49\" must be an integer from 50 to "
            "4000000");
  EXPECT_EQ(errorFor("serial:/dev/ttyS0@4000001"),
            "link address \"serial:/dev/ttyS0@4000001\": baud \"4000001\" must be an integer from "
            "50 to 4000000");
  EXPECT_EQ(errorFor("serial:/dev/ttyS0@"),
            "link address \"serial:/dev/ttyS0@\": baud \"\" must be an integer from 50 to 4000000");
  EXPECT_EQ(errorFor("serial:"),
            "link address \"serial:\" has no device: write serial:DEVICE[@BAUD][,PARITY][,FLOW]");
  EXPECT_EQ(errorFor("serial:@9600"),
            "link address \"serial:@9600\" has no device: write "
            "serial:DEVICE[@BAUD][,PARITY][,FLOW]");
  EXPECT_EQ(errorFor("serial:/dev/x,mark"),
            "link address \"serial:/dev/x,mark\": option \"mark\" must be a parity (none, even, "
            "odd) or a flow control (none, rtscts, xonxoff)");
  EXPECT_EQ(errorFor("serial:/dev/x@9600,rtscts,even"),
            "link address \"serial:/dev/x@9600,rtscts,even\": parity \"rtscts\" must be none, even "
            "or odd");
  EXPECT_EQ(errorFor("serial:/dev/x@9600,even,hw"),
            "link address \"serial:/dev/x@9600,even,hw\": flow control \"hw\" must be none, rtscts "
            "or xonxoff");
  EXPECT_EQ(errorFor("serial:/dev/x@9600,even,rtscts,1"),
            "link address \"serial:/dev/x@9600,even,rtscts,1\" has more than two options: write "
            "serial:DEVICE[@BAUD][,PARITY][,FLOW]");
  EXPECT_EQ(errorFor("serial:/dev/x,"),
            "link address \"serial:/dev/x,\": option \"\" must be a parity (none, even, odd) or a "
            "flow control (none, rtscts, xonxoff)");
  EXPECT_EQ(errorFor("serial:/dev/x\ty"),
            "link address \"serial:/dev/x\\x09y\": device \"/dev/x\\x09y\" must not hold control "
            "characters");
}

TEST(LinkAddress, HugeAndBinaryValuesAreShownShortAndPrintable) {
  const std::string huge(1 << 20, '7');
  const std::string shownAddress = "serial:/dev/x@" + std::string(46, '7') + "…";
  const std::string shownBaud = std::string(60, '7') + "…";
  const std::string message = errorFor("serial:/dev/x@" + huge);
  EXPECT_EQ(message, "link address \"" + shownAddress + "\": baud \"" + shownBaud +
                         "\" must be an integer from 50 to 4000000");

  const std::string binary("tcp://h:\x00\xff\x1b[2J", 14);
  EXPECT_EQ(errorFor(binary),
            "link address \"tcp://h:\\x00\\xFF\\x1B[2J\": port \"\\x00\\xFF\\x1B[2J\" must be an "
            "integer from 1 to 65535");

  const std::string longHost = "tcp://" + std::string(300, 'a') + ":1";
  EXPECT_EQ(errorFor(longHost), "link address \"tcp://" + std::string(54, 'a') + "…\": host \"" +
                                    std::string(60, 'a') +
                                    "…\" is not a host name or an IP address");
}

}  // namespace
}  // namespace trajlab
