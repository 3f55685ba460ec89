// TrajLab's firmware on the simulated board, streamed to by `trajlab-cli stream --mode ticks`
// through the board's pseudo-terminal: the paper example and a one-minute path end exact on the
// pins; a relay that drops and corrupts ends exact or in a reported safe stop; the E-stop input
// mid-run and a host that vanishes ramp down on the pins and end in a fault (exit 3).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "avr_sim_process.h"
#include "board_checks.h"
#include "pty_relay.h"
#include "support/cli_run.h"

namespace trajlab {
namespace {

using json = nlohmann::json;

const std::string kFirmware = builtProgram("firmware/trajlab-mega2560.elf");

// `stream SCENARIO --to ADDRESS --mode ticks --json` and more arguments; the host's report.
json streamTo(const std::string& address, std::vector<std::string> more, int* code) {
  std::vector<std::string> argv = {"stream", kPaper, "--to", address, "--mode", "ticks", "--json"};
  argv.insert(argv.end(), more.begin(), more.end());
  const CliResult r = runCoreCli(argv);
  *code = r.code;
  const json report = json::parse(r.out, nullptr, false);
  EXPECT_FALSE(report.is_discarded()) << r.out << r.err;
  return report.is_discarded() ? json::object() : report;
}

// The board's report once the host has gone and the board is at rest.
json boardReport(AvrSimProcess& sim) {
  EXPECT_TRUE(sim.waitForEnd()) << sim.err();
  return sim.report();
}

TEST(BoardStream, ThePaperExampleEndsExactOnThePins) {
  AvrSimProcess sim(kFirmware);
  int code = 0;
  const json host = streamTo(sim.address(), {}, &code);
  EXPECT_EQ(code, 0) << host.dump() << sim.err();
  const json board = boardReport(sim);
  expectExactOnThePins(host, board);
  EXPECT_EQ(board["timer_period_us"], 1000);
  EXPECT_EQ(board["runs"], 1);
}

// One minute at the board's 1 ms period: 60 000 entries, many times its buffer, in real time.
// Knot mode needs the planner the board does not have: refused before the first frame, naming it.
TEST(BoardStream, KnotModeIsRefusedBeforeTheFirstFrame) {
  AvrSimProcess sim(kFirmware);
  const CliResult r = runCoreCli({"stream", kPaper, "--to", sim.address(), "--mode", "knots"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            "controller \"mega2560-ramps\" at " + sim.address() +
                " runs tick mode only (HELLO modes = ticks): stream with --mode ticks");
  const json board = boardReport(sim);
  EXPECT_EQ(board["runs"], 0);
  EXPECT_EQ(board["steps"], json::array({0, 0}));
}

TEST(BoardStream, AOneMinutePathEndsExactOnThePins) {
  AvrSimProcess sim(kFirmware);
  int code = 0;
  const json host = streamTo(
      sim.address(), {"--set", "timing.mode=duration", "--set", "timing.duration=60"}, &code);
  EXPECT_EQ(code, 0) << host.dump() << sim.err();
  EXPECT_EQ(host["underruns"], 0);
  const json board = boardReport(sim);
  expectExactOnThePins(host, board);
  EXPECT_GE(board["periods"].get<int>(), 59000);
}

// Chunks dropped and corrupted both ways (seeded): the run ends exact, or the board stopped
// safely and said so (exit 3, a fault named), its pins at the count it reported either way.
TEST(BoardStream, ARelayThatDropsAndCorruptsEndsExactOrInAReportedSafeStop) {
  for (unsigned seed : {3u, 7u}) {
    AvrSimProcess sim(kFirmware);
    int code = 0;
    json host;
    long injected = 0;
    {
      PtyRelay relay(sim.device(), {0.05, 0.05, seed, -1});
      host = streamTo(relay.hostAddress(), {"--ack-timeout", "100"}, &code);
      injected = relay.dropped() + relay.corrupted();
    }
    const json board = boardReport(sim);
    EXPECT_GT(injected, 0);
    if (code == 0) {
      expectExactOnThePins(host, board);
    } else {
      EXPECT_EQ(code, 3) << host.dump();
      EXPECT_FALSE(host["faults"].empty()) << host.dump();
      EXPECT_EQ(board["pulses"], host["controller_pulses"]) << board.dump();
      expectSoundPins(board);
    }
  }
}

// The E-stop switch opens 1.5 s after the first step (the paper example takes about 3 s): the board
// ramps down and faults Estop; the host reports it (exit 3).
TEST(BoardStream, TheEstopInputMidRunRampsDownAndFaults) {
  AvrSimProcess sim(kFirmware, {"--estop-at", "1.5"});
  int code = 0;
  const json host = streamTo(sim.address(), {}, &code);
  EXPECT_EQ(code, 3) << host.dump() << sim.err();
  EXPECT_EQ(host["faults"], json::array({"Estop"})) << host.dump();
  const json board = boardReport(sim);
  EXPECT_EQ(board["pulses"], host["controller_pulses"]) << board.dump();
  EXPECT_EQ(board["stop"]["cause"], "E-stop pin") << board.dump();
  expectSoundPins(board);
  expectRampWithinDeceleration(board);
}

// The host vanishes mid-run (its port closed under it): the board's link timeout ramps it down
// (fault LinkLoss), and the host, whose link is gone, exits 3.
TEST(BoardStream, AHostThatVanishesLeavesTheBoardRampingDown) {
  AvrSimProcess sim(kFirmware);
  int code = 0;
  json host;
  {
    PtyRelay relay(sim.device(), {0, 0, 1, 5});  // half a second into the run
    host = streamTo(relay.hostAddress(), {}, &code);
    EXPECT_TRUE(relay.vanished());
  }
  EXPECT_EQ(code, 3) << host.dump();
  const json board = boardReport(sim);
  EXPECT_TRUE(board["host_left"].get<bool>());
  EXPECT_NE(board["pulses"], host["expected_pulses"]) << board.dump();
  expectSoundPins(board);
  expectRampWithinDeceleration(board);
}

}  // namespace
}  // namespace trajlab
