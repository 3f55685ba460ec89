// The host streaming to the emulated controller end to end (real loops, in-memory link): both
// modes and every method reach exactly the encoder counts the plan ends at; with faults injected
// the run still ends exact, or in a safe stop that names the fault — never silently wrong.

#include <gtest/gtest.h>

#include <cmath>

#include "common/resource_dir.h"
#include "emulator/stream_support.h"
#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method_info.h"
#include "scenario/scenario_file.h"

namespace trajlab {
namespace {

const std::string kPaper = paperExampleFile();

// round(q·ppr) of the path's first and last knot: where the encoders must start and end.
std::array<std::int64_t, kAxes> pathEndPulses(const Scenario& scenario, bool end) {
  const PreparedScenario prepared = prepare(scenario);
  const Joints q = end ? prepared.knots.q.back() : prepared.knots.q.front();
  const double ppr = emulatedHardware().axes[0].pulsesPerRad;
  return {std::llround(q[0] * ppr), std::llround(q[1] * ppr)};
}

EmulatorOptions fast() {
  EmulatorOptions options;
  options.fast = true;
  return options;
}

TEST(StreamEndToEnd, TickModeEndsAtThePlannedCounts) {
  const Scenario paper = loadScenario(kPaper);
  const StreamRun run = streamToEmulator(paper, {}, fast());
  EXPECT_TRUE(run.report.ok) << run.report.error;
  EXPECT_EQ(run.report.expectedPulses, pathEndPulses(paper, true));
  EXPECT_EQ(run.job.ticks.startPulses, pathEndPulses(paper, false));
  EXPECT_EQ(run.report.controllerPulses, run.report.expectedPulses);
  EXPECT_EQ(run.controllerStatus.state, ControllerState::Stopped);
  EXPECT_EQ(run.controllerStatus.executedTicks, run.job.ticks.pulses.size());
  // 3.1713 s at 1 ms: 3172 periods (the last one short).
  EXPECT_EQ(run.job.ticks.pulses.size(), 3172u);
  // No resend count is asked for: a busy machine may hold an ack past the resend timeout, and the
  // host then rightly sends the frame again (CI saw it in the CLI's stream).
  EXPECT_EQ(run.report.underruns, 0);
}

TEST(StreamEndToEnd, KnotModeRunsTheSamePlanOnTheController) {
  const Scenario paper = loadScenario(kPaper);
  StreamSettings knots;
  knots.mode = StreamMode::Knots;
  const StreamRun run = streamToEmulator(paper, knots, fast());
  EXPECT_TRUE(run.report.ok) << run.report.error;
  EXPECT_EQ(run.controllerStatus.executedTicks, 3172u);
  EXPECT_EQ(run.report.controllerPulses, pathEndPulses(paper, true));
  EXPECT_EQ(run.job.knots.size(), 9u);
  // The controller's plan is the host's: the same ticks as tick mode would send.
  EXPECT_EQ(run.job.ticks, streamToEmulator(paper, {}, fast()).job.ticks);
}

TEST(StreamEndToEnd, CartesianKnotsAreSolvedOnTheController) {
  const Scenario paper = loadScenario(kPaper);
  StreamSettings cartesian;
  cartesian.mode = StreamMode::Knots;
  cartesian.space = KnotSpace::Cartesian;
  const StreamRun run = streamToEmulator(paper, cartesian, fast());
  EXPECT_TRUE(run.report.ok) << run.report.error;
  EXPECT_EQ(run.report.controllerPulses, pathEndPulses(paper, true));
  EXPECT_DOUBLE_EQ(run.job.knots[0].position[0], 0.496);
}

TEST(StreamEndToEnd, EveryControllerMethodStreamsInKnotMode) {
  const Scenario paper = loadScenario(kPaper);
  for (const MethodInfo& info : allMethods()) {
    if (info.wireCode == 0) continue;  // not streamable
    StreamSettings settings;
    settings.mode = StreamMode::Knots;
    settings.method = info.method;
    const StreamRun run = streamToEmulator(paper, settings, fast());
    EXPECT_TRUE(run.report.ok) << info.id << ": " << run.report.error;
    EXPECT_EQ(run.report.controllerPulses, run.report.expectedPulses) << info.id;
    EXPECT_EQ(run.controllerStatus.executedTicks, run.job.ticks.pulses.size()) << info.id;
  }
}

TEST(StreamEndToEnd, DroppedAndCorruptedFramesAreResentAndTheCountsStayExact) {
  // 240 knot segments: many KNOTS frames too.
  const Scenario paper = loadScenario(kPaper, {"knots.segments=240"});
  for (StreamMode mode : {StreamMode::Ticks, StreamMode::Knots}) {
    EmulatorOptions faulty = fast();
    faulty.faults.drop = 0.1;
    faulty.faults.corrupt = 0.1;
    faulty.faults.seed = 7;
    StreamSettings settings;
    settings.mode = mode;
    HostOptions host;
    host.ackTimeoutMs = 50;
    const StreamRun run = streamToEmulator(paper, settings, faulty, host);
    EXPECT_TRUE(run.report.ok) << run.report.error;
    EXPECT_EQ(run.report.controllerPulses, run.report.expectedPulses);
    // Faults were injected; which frames they hit (the host's, or STATUS and ACK, which a later
    // STATUS makes good without a resend) depends on the timing.
    EXPECT_GT(run.injected, 0);
  }
}

// STOP in real time once the whole run is buffered (the paper's 3172 ticks fit the 4096
// entries): the controller ramps down to Stopped short of the plan's end, and the report says
// that it stopped on STOP (it used to say only that the counts differ).
TEST(StreamEndToEnd, AStopAfterTheWholeRunIsBufferedIsReportedAsAStop) {
  std::atomic<int> stops{0};
  const StreamRun run = streamToEmulator(
      loadScenario(kPaper), {}, EmulatorOptions{}, {}, emulatedHardware(),
      [&](const StreamProgress& p) {
        if (p.executedTicks > 300) stops = 1;
      },
      &stops);
  EXPECT_FALSE(run.report.ok);
  EXPECT_EQ(run.controllerStatus.state, ControllerState::Stopped);
  EXPECT_LT(run.controllerStatus.executedTicks, 3172u);
  EXPECT_EQ(run.report.error.rfind("stopped at tick ", 0), 0u) << run.report.error;
  EXPECT_NE(run.report.error.find(" of 3172 (STOP); encoder at "), std::string::npos)
      << run.report.error;
  EXPECT_TRUE(run.report.faults.empty());
}

TEST(StreamEndToEnd, ADisconnectEndsInASafeStopThatIsReported) {
  const Scenario paper = loadScenario(kPaper);
  EmulatorOptions cut = fast();
  // Real time, so that the run is moving when the link goes: every entry and START are in after
  // about 16 frames, then heartbeats come every 125 ms.
  cut.fast = false;
  cut.faults.disconnectAfter = 20;
  HostOptions host;
  host.lookaheadS = 0.2;
  const StreamRun run = streamToEmulator(paper, {}, cut, host);
  EXPECT_FALSE(run.report.ok);
  EXPECT_NE(run.report.error.find("link lost"), std::string::npos) << run.report.error;
  EXPECT_TRUE(run.totals.faultBits & kFaultLinkLoss);
  EXPECT_EQ(run.controllerStatus.state, ControllerState::Faulted);
}

TEST(StreamEndToEnd, AStallBeyondTheLinkTimeoutIsALinkLossTheHostNames) {
  // Every entry is in after about 16 frames: the stall comes while the buffer still holds
  // seconds of motion, and no frame arrives within the link timeout.
  const Scenario paper = loadScenario(kPaper);
  EmulatorOptions stall;
  stall.faults.stallMs = 1200;
  stall.faults.stallAfter = 18;
  StreamSettings settings;
  settings.linkTimeoutMs = 300;
  const StreamRun run = streamToEmulator(paper, settings, stall);
  EXPECT_FALSE(run.report.ok);
  EXPECT_EQ(run.report.faults, std::vector<std::string>{"LinkLoss"}) << run.report.error;
  EXPECT_EQ(run.controllerStatus.state, ControllerState::Faulted);
  EXPECT_LT(run.controllerStatus.executedTicks, 3172u);
}

TEST(StreamEndToEnd, AStallLongerThanTheBufferIsAnUnderrunTheHostNames) {
  // A 256-entry buffer holds 0.256 s; the controller stops reading for 0.8 s, well within its
  // 5 s link timeout: the buffer runs dry.
  const Scenario paper = loadScenario(kPaper);
  Hello small = emulatedHardware();
  small.bufferCapacity = 256;
  EmulatorOptions stall;
  stall.faults.stallMs = 800;
  stall.faults.stallAfter = 12;
  StreamSettings settings;
  settings.linkTimeoutMs = 5000;
  HostOptions host;
  host.lookaheadS = 0.1;
  const StreamRun run = streamToEmulator(paper, settings, stall, host, small);
  EXPECT_FALSE(run.report.ok);
  EXPECT_EQ(run.report.faults, std::vector<std::string>{"Underrun"}) << run.report.error;
  EXPECT_EQ(run.report.underruns, 1);
  EXPECT_EQ(run.controllerStatus.state, ControllerState::Faulted);
}

}  // namespace
}  // namespace trajlab
