#include "transport/link_address.h"

#include <arpa/inet.h>

#include <algorithm>
#include <cctype>
#include <optional>
#include <vector>

#include "common/error.h"
#include "common/message_text.h"

namespace trajlab {

namespace {

constexpr std::string_view kKnownForms = "tcp://HOST:PORT, serial:DEVICE[@BAUD]";
constexpr std::string_view kTcpForm = "tcp://HOST:PORT";
constexpr std::string_view kSerialForm = "serial:DEVICE[@BAUD][,PARITY][,FLOW]";
constexpr std::size_t kMaxHostName = 253;  // longest DNS name [characters]

std::string quoted(std::string_view value) {
  return "\"" + printable(value) + "\"";
}

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// The integer `text` holds when it is only digits and within [lo, hi].
std::optional<long long> integerIn(std::string_view text, long long lo, long long hi) {
  if (text.empty()) return std::nullopt;
  long long value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + (c - '0');
    if (value > hi) return std::nullopt;
  }
  if (value < lo) return std::nullopt;
  return value;
}

// Raises the errors of one address: "link address "TEXT"" and what is wrong.
class AddressErrors {
 public:
  explicit AddressErrors(std::string_view text) : prefix_("link address " + quoted(text)) {}

  // `link address "TEXT" has no port: write tcp://HOST:PORT` (a phrase after the address).
  [[noreturn]] void lacks(const std::string& phrase) const { throw Error(prefix_ + " " + phrase); }

  // `link address "TEXT": baud "12x" must be …` (a sentence after a colon).
  [[noreturn]] void fail(const std::string& sentence) const {
    throw Error(prefix_ + ": " + sentence);
  }

 private:
  std::string prefix_;
};

bool isHostNameCharacter(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_';
}

bool isIpv6Literal(const std::string& host) {
  in6_addr address;
  return inet_pton(AF_INET6, host.c_str(), &address) == 1;
}

std::uint16_t parsePort(std::string_view text, AddressUse use, const AddressErrors& errors) {
  const long long lo = use == AddressUse::Listen ? 0 : 1;
  const std::optional<long long> port = integerIn(text, 0, 65535);
  if (!port || *port < lo)
    errors.fail("port " + quoted(text) + " " + integerRangeRule(lo, 65535) +
                (port ? " (0 is only for listening)" : ""));
  return static_cast<std::uint16_t>(*port);
}

// "HOST:PORT" or "[IPV6]:PORT", after "tcp://".
LinkAddress parseTcp(std::string_view rest, AddressUse use, const AddressErrors& errors) {
  const std::string hint = ": write " + std::string(kTcpForm);
  LinkAddress address;
  address.kind = LinkKind::Tcp;
  std::string_view portText;
  if (!rest.empty() && rest.front() == '[') {
    const std::size_t close = rest.find(']');
    if (close == std::string_view::npos) errors.fail("\"[\" has no \"]\": write tcp://[IPV6]:PORT");
    address.host = std::string(rest.substr(1, close - 1));
    if (!isIpv6Literal(address.host))
      errors.fail("host " + quoted(rest.substr(0, close + 1)) + " is not an IPv6 address");
    const std::string_view after = rest.substr(close + 1);
    if (after.empty()) errors.lacks("has no port" + hint);
    if (after.front() != ':') errors.fail(quoted(after) + " where \":PORT\" belongs" + hint);
    portText = after.substr(1);
  } else {
    const std::size_t colon = rest.rfind(':');
    if (colon == std::string_view::npos) errors.lacks("has no port" + hint);
    const std::string_view host = rest.substr(0, colon);
    if (host.find(':') != std::string_view::npos)
      errors.fail("IPv6 host " + quoted(host) + " must be in brackets: write tcp://[IPV6]:PORT");
    if (host.empty()) errors.lacks("has no host" + hint);
    if (host.size() > kMaxHostName || !std::all_of(host.begin(), host.end(), isHostNameCharacter))
      errors.fail("host " + quoted(host) + " is not a host name or an IP address");
    address.host = std::string(host);
    portText = rest.substr(colon + 1);
  }
  if (portText.empty()) errors.lacks("has no port" + hint);
  address.port = parsePort(portText, use, errors);
  return address;
}

std::optional<Parity> parityFromName(std::string_view name) {
  for (Parity parity : {Parity::None, Parity::Even, Parity::Odd})
    if (lower(name) == parityName(parity)) return parity;
  return std::nullopt;
}

std::optional<FlowControl> flowFromName(std::string_view name) {
  for (FlowControl flow : {FlowControl::None, FlowControl::RtsCts, FlowControl::XonXoff})
    if (lower(name) == flowControlName(flow)) return flow;
  return std::nullopt;
}

std::vector<std::string_view> splitAtCommas(std::string_view text) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma - start));
    if (comma == std::string_view::npos) return parts;
    start = comma + 1;
  }
}

// ",PARITY", ",FLOW" or ",PARITY,FLOW", after the baud.
void parseSerialOptions(std::string_view options, LinkAddress& address,
                        const AddressErrors& errors) {
  const std::vector<std::string_view> parts = splitAtCommas(options);
  if (parts.size() > 2)
    errors.lacks("has more than two options: write " + std::string(kSerialForm));
  if (parts.size() == 1) {
    if (const auto parity = parityFromName(parts[0])) {
      address.parity = *parity;
    } else if (const auto flow = flowFromName(parts[0])) {
      address.flow = *flow;
    } else {
      errors.fail("option " + quoted(parts[0]) +
                  " must be a parity (none, even, odd) or a flow control (none, rtscts, xonxoff)");
    }
    return;
  }
  const auto parity = parityFromName(parts[0]);
  if (!parity) errors.fail("parity " + quoted(parts[0]) + " must be none, even or odd");
  const auto flow = flowFromName(parts[1]);
  if (!flow) errors.fail("flow control " + quoted(parts[1]) + " must be none, rtscts or xonxoff");
  address.parity = *parity;
  address.flow = *flow;
}

// "DEVICE[@BAUD][,PARITY][,FLOW]", after "serial:".
LinkAddress parseSerial(std::string_view rest, const AddressErrors& errors) {
  LinkAddress address;
  address.kind = LinkKind::Serial;
  const std::size_t deviceEnd = std::min(rest.find('@'), rest.find(','));
  const std::string_view device = rest.substr(0, deviceEnd);
  if (device.empty()) errors.lacks("has no device: write " + std::string(kSerialForm));
  const auto isControl = [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7F; };
  if (std::any_of(device.begin(), device.end(), isControl))
    errors.fail("device " + quoted(device) + " must not hold control characters");
  address.device = std::string(device);
  if (deviceEnd == std::string_view::npos) return address;
  std::string_view after = rest.substr(deviceEnd);
  if (after.front() == '@') {
    const std::size_t comma = after.find(',');
    const std::string_view baudText =
        after.substr(1, comma == std::string_view::npos ? std::string_view::npos : comma - 1);
    const std::optional<long long> baud = integerIn(baudText, kMinBaud, kMaxBaud);
    if (!baud) errors.fail("baud " + quoted(baudText) + " " + integerRangeRule(kMinBaud, kMaxBaud));
    address.baud = static_cast<int>(*baud);
    if (comma == std::string_view::npos) return address;
    after = after.substr(comma);
  }
  parseSerialOptions(after.substr(1), address, errors);
  return address;
}

}  // namespace

std::string_view parityName(Parity parity) {
  switch (parity) {
    case Parity::Even:
      return "even";
    case Parity::Odd:
      return "odd";
    case Parity::None:
      break;
  }
  return "none";
}

std::string_view flowControlName(FlowControl flow) {
  switch (flow) {
    case FlowControl::RtsCts:
      return "rtscts";
    case FlowControl::XonXoff:
      return "xonxoff";
    case FlowControl::None:
      break;
  }
  return "none";
}

std::string LinkAddress::text() const {
  if (kind == LinkKind::Tcp) {
    const bool ipv6 = host.find(':') != std::string::npos;
    return "tcp://" + (ipv6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
  }
  std::string out = "serial:" + device + "@" + std::to_string(baud);
  if (parity != Parity::None) out += "," + std::string(parityName(parity));
  if (flow != FlowControl::None) out += "," + std::string(flowControlName(flow));
  return out;
}

LinkAddress parseLinkAddress(std::string_view text, AddressUse use) {
  const AddressErrors errors(text);
  const std::string known = " (known: " + std::string(kKnownForms) + ")";
  if (text.empty()) errors.lacks("is empty: write tcp://HOST:PORT or serial:DEVICE[@BAUD]");
  const std::size_t colon = text.find(':');
  const std::string_view scheme = text.substr(0, colon);
  const bool schemeShaped =
      colon != std::string_view::npos && !scheme.empty() &&
      std::isalpha(static_cast<unsigned char>(scheme.front())) &&
      std::all_of(scheme.begin(), scheme.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.';
      });
  if (!schemeShaped) errors.lacks("has no scheme" + known);
  const std::string_view rest = text.substr(colon + 1);
  if (lower(scheme) == "tcp") {
    if (rest.substr(0, 2) != "//") errors.lacks("lacks the \"//\": write " + std::string(kTcpForm));
    return parseTcp(rest.substr(2), use, errors);
  }
  if (lower(scheme) == "serial") return parseSerial(rest, errors);
  errors.fail("unknown scheme " + quoted(scheme) + known);
}

}  // namespace trajlab
