// Fuzz target `host_link`: the first byte chooses the run (bit 0: knot mode, bit 1: Cartesian
// knots), the rest is a controller's script (link_script.h) played to the host as `stream` and
// the window play a controller to it: the HELLO asked for (requestHello, through FrameLink's
// decoder), the job made for a short stretch of the paper example on that HELLO (link_job.h,
// makeStreamJob; a timer period under kMinTimerPeriodUs is not streamed), then a HostSession
// fed every frame that arrives and polled after every step, on a clock the script's waits move;
// actions: even a STOP, odd an ESTOP. The end of the input is the link closing. Bad controller
// bytes must end in trajlab::Error (a refused HELLO or job, the session's own report otherwise).

#include "emulator/controller.h"
#include "fuzz/answer_cache.h"
#include "fuzz/link_job.h"
#include "fuzz/link_script.h"
#include "host/host_loop.h"
#include "host/stream_job.h"

namespace {

using namespace trajlab;

// The shortest timer period streamed [µs]: the run's 553 ticks of 1 ms become 11 060 (at 1 µs a
// HELLO would ask for 553 000, seconds of work per input).
constexpr std::uint32_t kMinTimerPeriodUs = 50;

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

// The job of the run `flags` for `hello`, or makeStreamJob's refusal, thrown again. A job costs
// milliseconds to plan whatever its length (the joint path is walked at 512 points at least), and
// the inputs the fuzzer mutates share a few hundred HELLOs: up to 512 answers are kept, at most
// 512 × 44 KB (11 060 ticks).
const StreamJob& jobFor(std::uint8_t flags, const Hello& hello) {
  static fuzz::AnswerCache<std::vector<std::uint8_t>, StreamJob> jobs(512);
  std::vector<std::uint8_t> key = encodePayload(hello);
  key.push_back(flags);
  return jobs.answer(
      key, [&] { return makeStreamJob(fuzz::linkScenario(), fuzz::linkSettings(flags), hello); });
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
    if (hello.timerPeriodUs < kMinTimerPeriodUs) return 0;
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
