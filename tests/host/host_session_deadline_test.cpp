// A controller that answers but never progresses used to hold the host forever (HEARTBEATs and
// STATUS kept the link alive): a credit that stays 0, START acknowledged and nothing executed,
// Running forever after the last period, STOP and ESTOP acknowledged and ignored. Each phase of
// the session now has a deadline derived from HELLO and the run: each of these controllers, on a
// clock the test moves, ends the session with the phase and its deadline named. A third stop
// request ends a session at once.

#include <gtest/gtest.h>

#include <thread>

#include "emulator/controller.h"
#include "host/host_loop.h"
#include "host/session_deadlines.h"
#include "host/stream_job.h"
#include "scenario/scenario.h"
#include "support/memory_link.h"
#include "support/paper_job.h"
#include "support/scripted_controller.h"

namespace trajlab {
namespace {

const Hello kHardware = emulatedHardware();

// The paper example slowed to a run that outlasts every deadline (48.6 s).
const StreamJob& slowJob() {
  static const StreamJob job = [] {
    Scenario slow = paperExample();
    slow.timing.speed *= 0.0625;
    return makeStreamJob(slow, {}, kHardware);
  }();
  return job;
}

TEST(HostSessionDeadlines, AWorkingControllerEndsOkLongBeforeAnyDeadline) {
  const ScriptedRun run = runScripted(paperJob(), kHardware, {});
  EXPECT_TRUE(run.report.ok) << run.report.error;
  EXPECT_EQ(paperJob().ticks.pulses.size(), 3172u);
  EXPECT_LT(run.endedMs, 3300);
}

TEST(HostSessionDeadlines, TheDeadlinesFollowWhatHelloAnnounced) {
  StreamJob job;
  job.config.linkTimeoutMs = 500;
  job.ticks.pulses = {{100, -30}, {200, 0}, {-50, -120}};
  Hello hello = kHardware;
  hello.axes[0].maxPulseAccel = 100000;  // 201 pulses a ms at 1e5 pulses/s²: a 2.01 s ramp
  SessionDeadlines d = sessionDeadlines(job, hello, {});
  EXPECT_EQ(d.linkMs, 5000 + 200 * 11);            // the floor and 11 sendings of a frame
  EXPECT_EQ(d.runMs, 5000 + 500 + 2 * (100 + 1));  // and the link timeout, two STATUS
  EXPECT_EQ(d.stopMs, 5000 + 200 * 11 + 2010);     // and the longest ramp
  EXPECT_EQ(d.finishMs(3172), 5000 + 2 * 3172);    // and twice the run still to come
  // A one-second timer period, a serial link at 11 520 bytes/s, a longer floor.
  hello.timerPeriodUs = 1000000;
  HostOptions serial;
  serial.linkBytesPerS = 11520;
  serial.deadlineFloorMs = 10000;
  d = sessionDeadlines(job, hello, serial);
  EXPECT_EQ(d.linkMs, 10000 + 200 * 11 + 718);  // 8 frames of 1033 bytes: 717.4 ms
  EXPECT_EQ(d.runMs, 10000 + 500 + 2 * (100 + 1000));
  EXPECT_EQ(d.finishMs(3), 10000 + 2 * 3000);
}

TEST(HostSessionDeadlines, ACreditThatStaysZeroTimesOutWaitingForCredit) {
  ControllerScript noCredit;
  noCredit.givesCredit = false;
  const ScriptedRun run = runScripted(paperJob(), kHardware, noCredit);
  EXPECT_FALSE(run.report.ok);
  EXPECT_EQ(run.report.error,
            "timed out waiting for credit: no entry accepted within 7.2 s (the phase's "
            "deadline); 0 of 3172 entries sent, credit 0 of a 4096-entry buffer");
  EXPECT_EQ(run.endedMs, 7210);
}

// Staying Configured after START, or Running with nothing executed.
TEST(HostSessionDeadlines, NothingExecutedAfterStartTimesOutWaitingForExecution) {
  for (const bool running : {false, true}) {
    ControllerScript stuck;
    (running ? stuck.executes : stuck.runs) = false;
    const ScriptedRun run = runScripted(paperJob(), kHardware, stuck);
    EXPECT_EQ(run.report.error,
              std::string("timed out waiting for execution: no period executed within 5.702 s "
                          "(the phase's deadline); the controller reports ") +
                  (running ? "Running" : "Configured") + " at tick 0 of 3172");
  }
}

TEST(HostSessionDeadlines, RunningForeverAfterTheLastPeriodTimesOutWaitingForTheFinalStatus) {
  ControllerScript endless;
  endless.ends = false;
  const ScriptedRun run = runScripted(paperJob(), kHardware, endless);
  // The whole run is accepted at once (the buffer holds it): the end is due 3.172 s later, and
  // waited for twice that and the floor.
  EXPECT_EQ(run.report.error,
            "timed out waiting for the final STATUS: no Stopped at the end of the run within "
            "11.344 s (the phase's deadline); the controller reports Running at tick 3172 of "
            "3172");
}

// The slow run's deadline for the answer to STOP or ESTOP [ms]: the floor, 11 sendings of STOP
// and its ramp (at most 31 pulses a period at 3.2e7 pulses/s²: 1 ms).
constexpr std::int64_t kSlowStopMs = 5000 + 2200 + 1;

TEST(HostSessionDeadlines, AnIgnoredStopOrEstopTimesOutWaitingForItsAnswer) {
  ASSERT_EQ(sessionDeadlines(slowJob(), kHardware, {}).stopMs, kSlowStopMs);
  for (const bool estop : {false, true}) {
    ControllerScript deaf;
    (estop ? deaf.heedsEstop : deaf.heedsStop) = false;
    const ScriptedRun run =
        runScripted(slowJob(), kHardware, deaf, {}, estop ? -1 : 1000, estop ? 1000 : -1);
    EXPECT_EQ(run.report.error.rfind(std::string("timed out waiting for the answer to ") +
                                         (estop ? "ESTOP" : "STOP") +
                                         ": not at rest within 7.201 s (the phase's deadline); "
                                         "the controller reports Running at tick ",
                                     0),
              0u)
        << run.report.error;
    EXPECT_GT(run.endedMs, 1000 + kSlowStopMs);
    EXPECT_LE(run.endedMs, 1000 + kSlowStopMs + 10);
    // Unanswered, ESTOP went out again each resend timeout (STOP: acknowledged, not resent).
    EXPECT_EQ(run.report.resends > 0, estop);
  }
}

TEST(HostSessionDeadlines, AHeededStopOrEstopEndsAtOnce) {
  const ScriptedRun stopped = runScripted(slowJob(), kHardware, {}, {}, 1000);
  EXPECT_EQ(stopped.report.error.rfind("stopped at tick ", 0), 0u) << stopped.report.error;
  EXPECT_LE(stopped.endedMs, 1010);
  const ScriptedRun estopped = runScripted(slowJob(), kHardware, {}, {}, -1, 1000);
  EXPECT_EQ(estopped.report.error.rfind("the controller stopped safely after a fault: Estop", 0),
            0u)
      << estopped.report.error;
  EXPECT_LE(estopped.endedMs, 1010);
  EXPECT_EQ(estopped.report.resends, 0);
}

// The third stop request through the loop the CLI and the window run, on a controller that
// ignores STOP and ESTOP: the session ends at once, saying where the controller was (the floor is
// an hour, so no deadline can end it first).
TEST(HostSessionDeadlines, AThirdStopRequestEndsTheSessionAtOnce) {
  auto [hostEnd, controllerEnd] = MemoryLink::pair();
  ControllerScript deaf;
  deaf.heedsStop = deaf.heedsEstop = false;
  deaf.ends = false;
  ScriptedController controller(kHardware, deaf);
  std::atomic<bool> stop{false};
  std::thread server([&] { serveScripted(*controllerEnd, controller, stop); });
  std::atomic<int> stops{0};
  std::thread user([&] {
    while (!controller.seenConfig()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    stops = 1;
    while (!controller.seenStop()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    stops = 2;
    while (!controller.seenEstop()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    stops = 3;
  });
  FrameLink link(*hostEnd);
  const Hello hello = requestHello(link);
  HostOptions patient;
  patient.deadlineFloorMs = 3'600'000;
  HostSession session(paperJob(), hello, patient, hostClockMs());
  const StreamReport report = runSession(link, session, {}, &stops);
  user.join();
  stop = true;
  hostEnd->close();
  server.join();
  EXPECT_FALSE(report.ok);
  EXPECT_EQ(report.error.rfind("ended by a third stop request before the controller came to "
                               "rest: the controller reports ",
                               0),
            0u)
      << report.error;
  EXPECT_NE(report.error.find(" (it may still be moving)"), std::string::npos) << report.error;
}

}  // namespace
}  // namespace trajlab
