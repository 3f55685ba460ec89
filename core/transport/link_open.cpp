#include "transport/link_open.h"

#include "transport/link_address.h"
#include "transport/serial_link.h"
#include "transport/tcp_link.h"

namespace trajlab {

std::unique_ptr<ByteLink> openLink(const std::string& address, int timeoutMs) {
  const LinkAddress parsed = parseLinkAddress(address, AddressUse::Connect);
  if (parsed.kind == LinkKind::Serial) return openSerial(parsed);
  return connectTcp(parsed, timeoutMs);
}

}  // namespace trajlab
