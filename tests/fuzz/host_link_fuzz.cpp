// Fuzz target `host_link`: the first byte chooses the run (bit 0: knot mode, bit 1: Cartesian
// knots), the rest is a controller's script (link_script.h) played to the host as `stream` and
// the window play a controller to it: the HELLO asked for (requestHello, through FrameLink's
// decoder), the job made for the paper example on that HELLO (makeStreamJob), then a HostSession
// fed every frame that arrives and polled after every step, on a clock the script's waits move;
// actions: even a STOP, odd an ESTOP. The end of the input is the link closing. Bad controller
// bytes must end in trajlab::Error (a refused HELLO or job, the session's own report otherwise).

#include "emulator/controller.h"
#include "fuzz/link_script.h"
#include "host/host_loop.h"
#include "host/stream_job.h"

namespace {

using namespace trajlab;

// A link whose peer is the script: a read gives the next step's bytes, or acts out a wait or an
// action and gives nothing; past the end the peer has closed. What the host writes is checked to
// be frames (FrameLink encodes them) and dropped.
class ScriptLink : public ByteLink {
 public:
  ScriptLink(fuzz::LinkScript& script, std::function<void(const fuzz::Step&)> onStep)
      : script_(script), onStep_(std::move(onStep)) {}
  std::string name() const override { return "fuzz:controller"; }
  void write(std::span<const std::uint8_t>) override {}
  std::vector<std::uint8_t> read(int) override {
    const std::optional<fuzz::Step> step = script_.next();
    if (!step) throw LinkClosed("link fuzz:controller closed by the peer");
    if (step->kind == fuzz::Step::Kind::Bytes) return step->bytes;
    onStep_(*step);
    return {};
  }
  void close() override {}

 private:
  fuzz::LinkScript& script_;
  std::function<void(const fuzz::Step&)> onStep_;
};

// The job of the paper example in mode `flags` for `hello` (the last one made, kept: most inputs
// ask for the same).
const StreamJob& jobFor(std::uint8_t flags, const Hello& hello) {
  static std::optional<std::pair<std::uint8_t, Hello>> key;
  static StreamJob job;
  if (!key || key->first != flags || !(key->second == hello)) {
    StreamSettings settings;
    settings.mode = flags & 1 ? StreamMode::Knots : StreamMode::Ticks;
    settings.space = flags & 2 ? KnotSpace::Cartesian : KnotSpace::Joint;
    key.reset();
    job = makeStreamJob(paperExample(), settings, hello);
    key.emplace(flags, hello);
  }
  return job;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::int64_t nowMs = 0;
  HostSession* session = nullptr;
  fuzz::LinkScript script({data + 1, size - 1});
  ScriptLink link(script, [&](const fuzz::Step& step) {
    if (step.kind == fuzz::Step::Kind::Wait) nowMs += step.value;
    if (step.kind == fuzz::Step::Kind::Act && session) {
      if (step.value % 2 == 0) session->requestStop();
      if (step.value % 2 == 1) session->requestEstop();
    }
  });
  FrameLink frames(link);
  try {
    const Hello hello = requestHello(frames);
    HostSession host(jobFor(data[0] & 3, hello), hello, HostOptions{}, nowMs);
    session = &host;
    while (!host.finished()) {
      try {
        frames.send(host.poll(nowMs));
        for (const Frame& frame : frames.receive(0)) host.receive(frame, nowMs);
      } catch (const LinkClosed& e) {
        host.linkLost(std::string("link lost: ") + e.what(), nowMs);
      }
    }
  } catch (const Error&) {
  }
  return 0;
}
