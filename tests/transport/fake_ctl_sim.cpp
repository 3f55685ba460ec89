// A stand-in for trajlab-ctl-sim in LocalEmulator's tests: it takes the same `--listen ADDRESS`
// and behaves as `--mode` says:
//   echo          listens (Listener), prints "listening on ADDRESS", echoes every host's bytes;
//                 exits when its stdin closes, printing its totals
//   ignore-stdin  like echo, but keeps running when its stdin closes; exits on SIGTERM
//   garbage       prints "hello there" as its first line
//   silent        prints nothing on stdout
//   exit          exits at once with code 3
//   group         prints "listening on tcp://127.0.0.1:9" (not listening), then whether it runs
//                 in a process group of its own, not its parent's; exits when its stdin closes
// It always writes its arguments to stderr first.

#include <poll.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "transport/link_listener.h"

namespace {

volatile std::sig_atomic_t terminated = 0;

void onTerminate(int) {
  terminated = 1;
}

// Whether stdin has reached its end (checked without waiting).
bool stdinClosed() {
  pollfd input{STDIN_FILENO, POLLIN, 0};
  if (::poll(&input, 1, 0) <= 0) return false;
  char byte;
  return ::read(STDIN_FILENO, &byte, 1) <= 0;
}

void waitForStdinEnd() {
  while (!terminated && !stdinClosed()) ::poll(nullptr, 0, 20);
}

int echo(const std::string& listen, bool heedStdin) {
  trajlab::Listener listener = trajlab::Listener::listenTcp(listen);
  std::printf("listening on %s\n", listener.address().c_str());
  std::fflush(stdout);
  long echoed = 0;
  std::unique_ptr<trajlab::ByteLink> link;
  while (!terminated && !(heedStdin && stdinClosed())) {
    if (!link) link = listener.accept(20);
    if (!link) continue;
    try {
      const std::vector<std::uint8_t> bytes = link->read(20);
      link->write(bytes);
      echoed += static_cast<long>(bytes.size());
    } catch (const trajlab::LinkClosed& closed) {
      std::fprintf(stderr, "fake: %s\n", closed.what());
      link.reset();
    }
  }
  std::printf("fake: echoed %ld bytes\n", echoed);
  std::fprintf(stderr, "fake: %s\n", terminated ? "terminated" : "stdin closed");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGTERM, onTerminate);
  std::string mode = "echo", listen;
  std::string arguments;
  for (int i = 1; i < argc; ++i) {
    arguments += std::string(i > 1 ? " " : "") + argv[i];
    if (std::strcmp(argv[i], "--mode") == 0 && i + 1 < argc) mode = argv[i + 1];
    if (std::strcmp(argv[i], "--listen") == 0 && i + 1 < argc) listen = argv[i + 1];
  }
  std::fprintf(stderr, "fake: arguments %s\n", arguments.c_str());
  std::fflush(stderr);
  if (mode == "echo") return echo(listen, true);
  if (mode == "ignore-stdin") return echo(listen, false);
  if (mode == "garbage") {
    std::printf("hello there\n");
    std::fflush(stdout);
  }
  if (mode == "exit") return 3;
  if (mode == "group") {
    std::printf("listening on tcp://127.0.0.1:9\nfake: %s\n",
                ::getpgrp() == ::getpgid(::getppid()) ? "in its parent's process group"
                                                      : "in a process group of its own");
    std::fflush(stdout);
  }
  waitForStdinEnd();
  return 0;
}
