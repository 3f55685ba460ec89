// The host's tick stream: exact pulse sums over a whole run, the axis-limit check that refuses a
// plan before the first frame, the job's refusals, and the tick file round trip and its refusals.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "common/error.h"
#include "common/resource_dir.h"
#include "emulator/controller.h"
#include "host/stream_job.h"
#include "io/tick_file.h"
#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method.h"
#include "plan/method_info.h"
#include "scenario/scenario_file.h"
#include "support/error_of.h"
#include "support/test_folder.h"

namespace trajlab {
namespace {

const std::string kPaper = paperExampleFile();

TEST(TickStream, ThePulsesOfARunSumToTheQuantisedDisplacementForEveryMethod) {
  const Scenario paper = loadScenario(kPaper, {"knots.segments=60"});
  const PreparedScenario prepared = prepare(paper);
  const double ppr = 31830.988618379067;
  for (const MethodInfo& info : allMethods()) {
    const TickStream ticks = planTicks(paper, info.method, 1000, {ppr, ppr});
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(ticks.startPulses[i], std::llround(prepared.knots.q.front()[i] * ppr)) << info.id;
      EXPECT_EQ(ticks.endPulses()[i], std::llround(prepared.knots.q.back()[i] * ppr)) << info.id;
    }
    EXPECT_EQ(ticks.pulses.size(), 3172u) << info.id;
  }
}

TEST(TickStream, APlanTheAxesCannotFollowIsRefusedBeforeTheFirstFrame) {
  const Scenario paper = loadScenario(kPaper);
  Hello slow = emulatedHardware();
  slow.axes[1].maxPulseRate = 10000;  // 0.31 rad/s
  EXPECT_EQ(errorOf([&] { makeStreamJob(paper, {}, slow); }),
            "cannot stream: axis 2 (θ2) at t = 0 s (tick 0): 16 pulses in a period is beyond "
            "max_pulse_rate (at most 10 a period); that is 0.502655 rad/s, the axis allows "
            "0.314159 rad/s");
  Hello stiff = emulatedHardware();
  stiff.axes[0].maxPulseAccel = 1000000;  // 31.4 rad/s²: the linear end starts with a step
  EXPECT_EQ(errorOf([&] { makeStreamJob(paper, {}, stiff); }),
            "cannot stream: axis 1 (θ1) at t = 0 s (tick 0): a change of -19 pulses between "
            "periods (from 0 to -19) is beyond max_pulse_accel (at most 2); that is 596.903 "
            "rad/s^2, the axis allows 31.4159 rad/s^2");
  // A method without velocity steps follows the same axis.
  StreamSettings lspb;
  lspb.method = Method::LspbCubic;
  EXPECT_EQ(errorOf([&] { makeStreamJob(paper, lspb, stiff); }), "");
}

// A resolution so coarse that the plan rounds to no pulse at all used to be streamed: nothing
// moved, the counts matched and the run ended "ok". Such a plan is refused, in either mode.
TEST(TickStream, APlanTheControllersResolutionRoundsToNoPulseIsRefused) {
  // 2 cm of the paper's line: θ1 stays within (-0.5, 0.5) rad and θ2 within (0.5, 1.5) rad.
  const Scenario shortLine = loadScenario(kPaper, {"path.points=[[0.496, 0.276], [0.496, 0.256]]"});
  Hello coarse = emulatedHardware();
  coarse.axes[0].pulsesPerRad = coarse.axes[1].pulsesPerRad = 1;
  const std::string refusal =
      "cannot stream: at the controller's pulses_per_rad (HELLO: 1, 1) every period of the plan "
      "rounds to 0 pulses on both axes: a stream must move the axes by at least one pulse";
  EXPECT_EQ(errorOf([&] { makeStreamJob(shortLine, {}, coarse); }), refusal);
  StreamSettings knots;
  knots.mode = StreamMode::Knots;
  EXPECT_EQ(errorOf([&] { makeStreamJob(shortLine, knots, coarse); }), refusal);
  // One pulse per milliradian moves them.
  coarse.axes[0].pulsesPerRad = coarse.axes[1].pulsesPerRad = 1000;
  EXPECT_EQ(errorOf([&] { makeStreamJob(shortLine, {}, coarse); }), "");
}

TEST(TickStream, AMethodOnlyAnOfflinePlannerCanRunIsRefused) {
  const Scenario paper = loadScenario(kPaper);
  StreamSettings global;
  global.method = Method::GlobalSpline;
  EXPECT_EQ(
      errorOf([&] { makeStreamJob(paper, global, emulatedHardware()); }),
      "cannot stream: method 'global-spline' is off-line (it needs the whole path): a controller "
      "cannot run it");
}

// A controller whose HELLO lacks a mode is refused that mode before CONFIG, named with its link
// (spec, HELLO): the board runs ticks only.
TEST(TickStream, AModeTheControllerDoesNotRunIsRefusedNamingIt) {
  Hello board = emulatedHardware();
  board.modes = kModeTicks;
  board.name = "mega2560-ramps";
  EXPECT_EQ(
      errorOf([&] { requireStreamMode(board, StreamMode::Knots, "serial:/dev/pts/3@500000"); }),
      "controller \"mega2560-ramps\" at serial:/dev/pts/3@500000 runs tick mode only (HELLO "
      "modes = ticks): stream with --mode ticks");
  EXPECT_EQ(errorOf([&] { requireStreamMode(board, StreamMode::Ticks, "x"); }), "");
  board.modes = kModeKnots;
  board.name = "";
  EXPECT_EQ(errorOf([&] { requireStreamMode(board, StreamMode::Ticks, "tcp://127.0.0.1:4000"); }),
            "controller at tcp://127.0.0.1:4000 runs knot mode only (HELLO modes = knots): stream "
            "with --mode knots");
}

// CONFIG's block_size is a u16 (spec, CONFIG): spline-block's larger block sizes used to be cut
// to their low 16 bits; they are refused, and the methods that ignore it send it capped.
TEST(TickStream, ABlockSizeCONFIGCannotHoldIsRefusedForSplineBlock) {
  StreamSettings knots;
  knots.mode = StreamMode::Knots;
  const Scenario big =
      loadScenario(kPaper, {"planner.method=spline-block", "planner.block_size=70000"});
  EXPECT_EQ(errorOf([&] { makeStreamJob(big, knots, emulatedHardware()); }),
            "cannot stream knots: planner.block_size = 70000, CONFIG's block_size holds 1 to "
            "65535: stream with --mode ticks");
  const Scenario cubic = loadScenario(kPaper, {"planner.method=cubic", "planner.block_size=70000"});
  EXPECT_EQ(makeStreamJob(cubic, knots, emulatedHardware()).config.blockSize, 65535);
}

TEST(TickStream, TheTickFileReadsBackExactly) {
  TestFolder folder;
  const TickStream ticks = planTicks(loadScenario(kPaper), std::nullopt, 1000,
                                     {31830.988618379067, 200000 / (2 * M_PI)});
  saveTickStream(ticks, folder.file("paper.ticks"));
  EXPECT_EQ(loadTickStream(folder.file("paper.ticks")), ticks);
  EXPECT_EQ(folder.names(), std::set<std::string>{"paper.ticks"});
}

TEST(TickStream, ABadTickFileIsRefusedWithItsLineAndRule) {
  TestFolder folder;
  const auto refusal = [&](const std::string& text) {
    const std::string file = folder.file("bad.ticks");
    std::ofstream(file) << text;
    return errorOf([&] { loadTickStream(file); });
  };
  const std::string header =
      "# TrajLab tick stream 1\ntimer_period_us,1000\npulses_per_rad,100,100\n"
      "start_pulses,0,0\nticks,2\naxis1,axis2\n";
  const std::string file = folder.file("bad.ticks");
  EXPECT_EQ(refusal(header + "1,2\n3,4\n"), "");
  EXPECT_EQ(refusal("{\"trajlab\": 1}\n"),
            file +
                " line 1: \"{\"trajlab\": 1}\" is not \"# TrajLab tick stream 1\": not a tick "
                "stream");
  EXPECT_EQ(refusal(header + "1,2\n3,x\n"),
            file + " line 8: \"3,x\" is not two integers from -32767 to 32767 (axis1,axis2)");
  EXPECT_EQ(refusal(header + "1,2\n40000,0\n"),
            file + " line 8: \"40000,0\" is not two integers from -32767 to 32767 (axis1,axis2)");
  EXPECT_EQ(refusal(header + "1,2\n"), file + " line 8: tick 1 of 2 expected, the file ends");
  EXPECT_EQ(refusal(header + "1,2\n3,4\n5,6\n"),
            file + " line 9: \"5,6\" follows the 2 ticks the file announces");
  EXPECT_EQ(refusal("# TrajLab tick stream 1\ntimer_period_us,0\n"),
            file +
                " line 2: \"timer_period_us,0\" must be timer_period_us,N with N an integer "
                "from 1 to 4294967295 [us]");
  EXPECT_EQ(refusal("# TrajLab tick stream 1\ntimer_period_us,1000\npulses_per_rad,nan,1\n"),
            file +
                " line 3: \"pulses_per_rad,nan,1\" must be pulses_per_rad,A,B with A and B "
                "positive finite numbers");
  EXPECT_EQ(refusal("# TrajLab tick stream 1\ntimer_period_us,1000\npulses_per_rad,1,1\n"
                    "start_pulses,0,0\nticks,99999999999\n"),
            file +
                " line 5: \"ticks,99999999999\" must be ticks,N with N an integer from 1 to "
                "10000000");
}

TEST(TickStream, AReplayMustMatchTheController) {
  TickStream ticks{2000, {100, 100}, {0, 0}, {{1, 1}}};
  EXPECT_EQ(errorOf([&] { replayJob(ticks, emulatedHardware(), 500); }),
            "cannot replay: the ticks are for a 2000 us period, the controller's is 1000 us");
  ticks.timerPeriodUs = 1000;
  EXPECT_EQ(errorOf([&] { replayJob(ticks, emulatedHardware(), 500); }),
            "cannot replay: the ticks are for 100 pulses/rad on axis 1, the controller has 31831");
}

}  // namespace
}  // namespace trajlab
