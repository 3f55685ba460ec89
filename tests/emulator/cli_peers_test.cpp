// trajlab-cli stream against peers that are not a working controller, on a loopback TCP port
// served from this process: one that accepts and closes at once (what an unroutable address
// behind a proxy does: it used to be reported as a controller serving another host), one that
// announces a resolution of 1e-300 pulses/rad (the stream of zero pulses used to end "ok"), and
// one that acknowledges STOP and ESTOP and goes on (a third Ctrl+C used to do nothing).

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <future>
#include <nlohmann/json.hpp>
#include <thread>

#include "emulator/controller.h"
#include "support/cli_run.h"
#include "support/scripted_controller.h"
#include "transport/link_listener.h"

// Qt after TrajLab's headers: its `emit` macro would rewrite PulseGenerator::emit.
#include <QCoreApplication>

namespace trajlab {
namespace {

using json = nlohmann::json;

// A peer on a loopback port in its own thread (a listener and its links belong to one thread):
// it takes one host and serves it with `serve` until the test ends.
class LoopbackPeer {
 public:
  explicit LoopbackPeer(std::function<void(ByteLink&, const std::atomic<bool>&)> serve)
      : thread_([this, serve] {
          Listener listener = Listener::listenTcp();
          address_.set_value(listener.address());
          std::unique_ptr<ByteLink> link;
          while (!link && !done_) link = listener.accept(20);
          if (link) serve(*link, done_);
        }) {}
  ~LoopbackPeer() {
    done_ = true;
    thread_.join();
  }
  std::string address() { return future_.get(); }

 private:
  std::promise<std::string> address_;
  std::shared_future<std::string> future_ = address_.get_future().share();
  std::atomic<bool> done_{false};
  std::thread thread_;
};

// The stream's Qt objects and the peer's live in different threads: the application object is
// made here, in the main thread, before the peer's thread makes its first Qt object.
class CliPeers : public ::testing::Test {
 protected:
  int argc_ = 1;
  char name_[16] = "emulator_tests";
  char* argv_[2] = {name_, nullptr};
  QCoreApplication application_{argc_, argv_};
};

TEST_F(CliPeers, APeerThatClosesBeforeAnyHelloIsNotCalledABusyController) {
  LoopbackPeer peer([](ByteLink& link, const std::atomic<bool>&) { link.close(); });
  const std::string address = peer.address();
  const CliResult r = runCoreCli({"stream", kPaper, "--to", address});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "no HELLO from " + address + " before the link closed (link " + address +
                       " closed by the peer): is a TrajLab controller there?\n");
}

TEST_F(CliPeers, AHelloOfOneInTenToTheThreeHundredPulsesPerRadIsRefused) {
  Hello tiny = emulatedHardware();
  tiny.axes[0].pulsesPerRad = tiny.axes[1].pulsesPerRad = 1e-300;
  ScriptedController controller(tiny, {});
  LoopbackPeer peer([&](ByteLink& link, const std::atomic<bool>& done) {
    serveScripted(link, controller, done);
  });
  const std::string address = peer.address();
  const CliResult r = runCoreCli({"stream", kPaper, "--to", address, "--json"});
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "refused the HELLO of the controller on " + address +
                       ": HELLO: pulses_per_rad[0] = 1e-300, must be from 1 to 1e9 pulses/rad (a "
                       "pulse from 1 rad down to 1 nrad)\n");
  EXPECT_FALSE(controller.seenConfig());
}

// SIGINT to this process while runCoreCli streams: InterruptAsStop counts it as the user's Ctrl+C.
void interrupt() {
  ::kill(::getpid(), SIGINT);
}

// Waits (the condition, not a time) for `seen`.
void waitFor(const std::function<bool()>& seen) {
  while (!seen()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

TEST_F(CliPeers, AThirdInterruptEndsTheStreamAtOnceWithItsReport) {
  ControllerScript deaf;
  deaf.heedsStop = deaf.heedsEstop = deaf.ends = false;
  ScriptedController controller(emulatedHardware(), deaf);
  LoopbackPeer peer([&](ByteLink& link, const std::atomic<bool>& done) {
    serveScripted(link, controller, done);
  });
  // The user, pressing Ctrl+C each time the controller saw the last one's frame.
  std::thread user([&] {
    waitFor([&] { return controller.seenStart(); });  // the interrupts are the stream's now
    interrupt();
    waitFor([&] { return controller.seenStop(); });
    interrupt();
    waitFor([&] { return controller.seenEstop(); });
    interrupt();
  });
  // An hour's floor: no deadline can end the stream before the third interrupt.
  const CliResult r = runCoreCli(
      {"stream", kPaper, "--to", peer.address(), "--json", "--deadline-floor", "3600000"});
  user.join();
  EXPECT_EQ(r.code, 3) << r.err;
  const json report = json::parse(r.out, nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << r.out << r.err;
  EXPECT_FALSE(report["ok"].get<bool>());
  const std::string error = report["error"].get<std::string>();
  EXPECT_EQ(error.rfind("ended by a third stop request before the controller came to rest: the "
                        "controller reports Running at tick ",
                        0),
            0u)
      << error;
}

}  // namespace
}  // namespace trajlab
