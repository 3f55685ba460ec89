#pragma once
// The controller's side of a link (what the emulator trajlab-ctl-sim listens with): a TCP server
// or a pseudo-terminal, handing out one host's link at a time. Blocking calls only: no
// QCoreApplication or event loop is needed; use a listener and its links in one thread.

#include <memory>
#include <string>

#include "link/byte_link.h"

namespace trajlab {

class Listener {
 public:
  // Listens on `address` (a TCP address, port 0: the system picks a free one). The host may be
  // "localhost", an IPv4 literal or an IPv6 literal in brackets; "0.0.0.0" or "[::]" for every
  // interface. Throws Error `cannot listen on tcp://127.0.0.1:80: The address is protected` or
  // the address's own Error.
  static Listener listenTcp(const std::string& address = "tcp://127.0.0.1:0");

  // Opens a pseudo-terminal whose slave a host opens as "serial:/dev/pts/N". Throws Error
  // "cannot open a pseudo-terminal: …".
  static Listener openPty();

  Listener(Listener&&) noexcept;
  Listener& operator=(Listener&&) noexcept;
  ~Listener();

  // Where hosts find it: "tcp://127.0.0.1:40123" (the real port when 0 was asked for) or
  // "/dev/pts/7". The emulator prints "listening on tcp://HOST:PORT" or "pty /dev/pts/N".
  std::string address() const;

  // The next host's link, waiting up to `waitMs` [ms]; nullptr when none came. One host at a
  // time: while the link handed out is open, accept gives nullptr.
  //  - TCP: the link of the next host that connects, named after the host ("tcp://127.0.0.1:
  //    53422"). A host that connects while a link is open is held for 500 ms (at most 8 such): if
  //    the open link ends meanwhile (a host that reconnects before its previous close was seen),
  //    it is served next; else it is sent kAnotherHostServed (a NAK WrongState) and closed (its
  //    reads get the NAK, then LinkClosed), during the open link's reads and writes or the next
  //    accept.
  //  - pty: a link over the master (PtyMasterLink), at once the first time and again after that
  //    link was closed. The master cannot tell when a host opens or closes the slave; bytes a
  //    host wrote before the link was handed out are read by it.
  std::unique_ptr<ByteLink> accept(int waitMs);

  // What listens: a TCP server or a pseudo-terminal (link_listener.cpp).
  class Source;

 private:
  explicit Listener(std::unique_ptr<Source> source);

  std::unique_ptr<Source> source_;
};

}  // namespace trajlab
