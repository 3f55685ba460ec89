// Fuzz target `emulator_link`: the bytes as a host's script (link_script.h) played to the emulated
// controller as trajlab-ctl-sim's link loop plays a host to it: what arrives through the frame
// decoder (FrameDecoder) into ControllerEmulator (receive, rejected), the timer interrupt every
// 1 ms period while it moves, STATUS every 100 ms, and actions: 0 the 100 ms timer now, 1 the
// link lost, 2 a host connecting again (a new decoder, HELLO). Knot mode runs TrajectoryTask.
// A controller answers bad bytes with a rejection or a NAK and never throws: the link loop does
// not catch (an exception would end trajlab-ctl-sim), so this target catches nothing.

#include "emulator/controller.h"
#include "fuzz/link_script.h"

namespace {

// Timer periods one input may run: 2 s of the emulated 1 ms timer, three times the run of the
// recorded sessions (link_job.h) and twice the ~1 000 ticks a 4 KB input holds. Time costs: each
// period is a timer interrupt, every 100th a STATUS.
constexpr long kMaxPeriods = 2'000;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace trajlab;
  ControllerEmulator controller(emulatedHardware());
  FrameDecoder decoder;
  long periods = 0;
  // One period of the timers; false once the input's periods are spent.
  const auto period = [&] {
    if (periods == kMaxPeriods) return false;
    if (controller.moving()) controller.timerInterrupt();
    if (++periods % 100 == 0) controller.statusTimer();
    return true;
  };
  controller.linkUp();
  fuzz::LinkScript script({data, size});
  while (const std::optional<fuzz::Step> step = script.next()) {
    switch (step->kind) {
      case fuzz::Step::Kind::Bytes:
        decoder.feed(step->bytes);
        while (std::optional<DecodedItem> item = decoder.next()) {
          if (const auto* malformed = std::get_if<MalformedFrame>(&*item)) {
            controller.rejected(*malformed);
          } else {
            controller.receive(std::get<Frame>(*item));
          }
        }
        break;
      case fuzz::Step::Kind::Wait:
        for (unsigned ms = 0; ms < step->value && period(); ++ms) {
        }
        break;
      case fuzz::Step::Kind::Act:
        if (step->value % 3 == 0) controller.statusTimer();
        if (step->value % 3 == 1) controller.linkLost("the link is lost (fuzz)");
        if (step->value % 3 == 2) {
          decoder = FrameDecoder();
          controller.linkUp();
        }
        break;
    }
    // Every answer is a frame the protocol allows (encodeFrame throws otherwise).
    for (const Frame& frame : controller.takeOutput()) encodeFrame(frame);
  }
  // The input ends: a frame begun is truncated, the link is gone, a moving controller comes to
  // rest.
  if (const std::optional<MalformedFrame> rest = decoder.flush()) controller.rejected(*rest);
  controller.linkLost("the input ends (fuzz)");
  while (controller.moving() && period()) {
  }
  for (const Frame& frame : controller.takeOutput()) encodeFrame(frame);
  return 0;
}
