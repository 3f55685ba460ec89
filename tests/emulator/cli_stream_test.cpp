// trajlab-cli stream against the real emulator program (trajlab-ctl-sim, started with --emulate or
// on a pseudo-terminal): both modes end at exactly the planned counts, fault runs end exact or in
// a safe stop with the fault named (exit 3), bad input and plans the axes cannot follow are
// refused before the first frame (exit 1), and the tick file replays.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "emulator_process.h"
#include "io/tick_file.h"
#include "support/cli_run.h"
#include "support/test_folder.h"

namespace trajlab {
namespace {

using json = nlohmann::json;

json reportOf(const CliResult& result) {
  const json report = json::parse(result.out, nullptr, false);
  EXPECT_FALSE(report.is_discarded()) << result.out << result.err;
  return report;
}

void expectExact(const json& report) {
  EXPECT_TRUE(report.value("ok", false)) << report.dump();
  EXPECT_EQ(report["controller_pulses"], report["expected_pulses"]);
  EXPECT_EQ(report["expected_pulses"], json::array({-34701, 31415}));
}

TEST(CliStream, ThePaperExampleStreamsExactlyInEitherMode) {
  for (const char* mode : {"ticks", "knots"}) {
    const CliResult r =
        runCoreCli({"stream", kPaper, "--emulate", "--mode", mode, "--json", "--", "--fast"});
    EXPECT_EQ(r.code, 0) << r.err;
    const json report = reportOf(r);
    expectExact(report);
    EXPECT_EQ(report["mode"], mode);
    // No resend count is asked for: a busy machine (CI's sanitizer tree saw 2) may hold an ack past
    // the resend timeout, and the host then rightly sends the frame again.
    EXPECT_EQ(report["underruns"], 0);
    EXPECT_NE(r.err.find("emulator: totals: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("final pulses [-34701, 31415]"), std::string::npos) << r.err;
  }
}

TEST(CliStream, CartesianKnotsStreamExactly) {
  const CliResult r = runCoreCli({"stream", kPaper, "--emulate", "--mode", "knots", "--knot-space",
                                  "cartesian", "--json", "--", "--fast"});
  EXPECT_EQ(r.code, 0) << r.err;
  expectExact(reportOf(r));
}

TEST(CliStream, TenPercentDropAndCorruptionStillEndExact) {
  for (const char* mode : {"ticks", "knots"}) {
    const CliResult r = runCoreCli({"stream",
                                    kPaper,
                                    "--emulate",
                                    "--mode",
                                    mode,
                                    "--json",
                                    "--set",
                                    "knots.segments=1000",
                                    "--set",
                                    "timing.speed=0.03",
                                    "--ack-timeout",
                                    "50",
                                    "--",
                                    "--fast",
                                    "--drop",
                                    "0.1",
                                    "--corrupt",
                                    "0.1",
                                    "--seed",
                                    "11"});
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    const json report = reportOf(r);
    EXPECT_TRUE(report.value("ok", false)) << report.dump();
    EXPECT_EQ(report["controller_pulses"], report["expected_pulses"]);
    // Faults were injected (which frames they hit depends on the timing of STATUS; a lost ACK
    // needs no resend when a STATUS acknowledges).
    const std::size_t at = r.err.find("injected: dropped ");
    ASSERT_NE(at, std::string::npos) << r.err;
    int dropped = 0, corrupted = 0;
    ASSERT_EQ(
        std::sscanf(r.err.c_str() + at, "injected: dropped %d, corrupted %d", &dropped, &corrupted),
        2);
    EXPECT_GT(dropped + corrupted, 0) << r.err;
  }
}

TEST(CliStream, ALinkWithLatencyStillEndsExact) {
  // 40 ms each way: ten times the resend timeout's floor; the measured round trip sets it.
  for (const char* mode : {"ticks", "knots"}) {
    const CliResult r = runCoreCli(
        {"stream", kPaper, "--emulate", "--mode", mode, "--json", "--", "--delay", "40"});
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    expectExact(reportOf(r));
  }
}

TEST(CliStream, ADisconnectIsASafeStopWithExitThree) {
  const CliResult r =
      runCoreCli({"stream", kPaper, "--emulate", "--json", "--", "--disconnect-after", "20"});
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  const json report = reportOf(r);
  EXPECT_FALSE(report["ok"].get<bool>());
  EXPECT_EQ(report["error"].get<std::string>().rfind("link lost", 0), 0u) << report.dump();
  EXPECT_NE(r.err.find("faults 1 (LinkLoss)"), std::string::npos) << r.err;
}

TEST(CliStream, AStallBeyondTheLinkTimeoutNamesTheFault) {
  const CliResult r = runCoreCli({"stream", kPaper, "--emulate", "--json", "--link-timeout", "300",
                                  "--", "--stall", "1200", "--stall-after", "18"});
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  const json report = reportOf(r);
  EXPECT_EQ(report["faults"], json::array({"LinkLoss"})) << report.dump();
  EXPECT_NE(report["error"].get<std::string>().find("the controller stopped safely after a fault: "
                                                    "LinkLoss, at tick "),
            std::string::npos)
      << report.dump();
}

TEST(CliStream, APlanTheAxesCannotFollowIsNeverSent) {
  const CliResult r =
      runCoreCli({"stream", kPaper, "--emulate", "--", "--fast", "--max-rate", "10000"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            kPaper +
                ": cannot stream: axis 1 (θ1) at t = 0 s (tick 0): -19 pulses in a period is "
                "beyond max_pulse_rate (at most 10 a period); that is 0.596903 rad/s, the "
                "axis allows 0.314159 rad/s");
  EXPECT_EQ(r.out, "");
}

// Knot mode to a controller whose HELLO announces ticks only is refused before CONFIG, naming the
// controller and its link, as a plan the axes cannot follow is (exit 1, no report).
TEST(CliStream, KnotModeToATickOnlyControllerIsRefusedBeforeConfig) {
  const CliResult r = runCoreCli({"stream", kPaper, "--emulate", "--mode", "knots", "--json", "--",
                                  "--fast", "--modes", "ticks"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(std::regex_match(
      r.err, std::regex("controller \"trajlab-ctl-sim\" at tcp://127\\.0\\.0\\.1:[0-9]+ runs tick "
                        "mode only \\(HELLO modes = ticks\\): stream with --mode ticks\n")))
      << r.err;
}

TEST(CliStream, WhatValidateRefusesIsNeverSent) {
  const CliResult r =
      runCoreCli({"stream", kPaper, "--emulate", "--set", "planner.method=block-434", "--set",
                  "knots.segments=2", "--", "--fast"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            kPaper + ": method 'block-434' needs at least 3 knot segments, got 2");
}

TEST(CliStream, TheExportedTicksReplayExactly) {
  TestFolder folder;
  const std::string ticks = folder.file("paper.ticks");
  CliResult r = runCoreCli({"stream", kPaper, "--emulate", "--mode", "knots", "--export-ticks",
                            ticks, "--json", "--", "--fast"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(loadTickStream(ticks).pulses.size(), 3172u);
  r = runCoreCli({"stream", "--replay", ticks, "--emulate", "--json", "--", "--fast"});
  EXPECT_EQ(r.code, 0) << r.err;
  expectExact(reportOf(r));
}

TEST(CliStream, UsageErrorsAreNamed) {
  const auto usage = [](const std::vector<std::string>& argv) {
    const CliResult r = runCoreCli(argv);
    EXPECT_EQ(r.code, 2);
    return r.err.substr(0, r.err.find('\n'));
  };
  EXPECT_EQ(usage({"stream", kPaper}),
            "trajlab-cli stream: give --to tcp://HOST:PORT | serial:DEVICE[@BAUD], or --emulate");
  EXPECT_EQ(usage({"stream", kPaper, "--to", "tcp://127.0.0.1:1", "--emulate"}),
            "trajlab-cli stream: give --to tcp://HOST:PORT | serial:DEVICE[@BAUD], or --emulate");
  EXPECT_EQ(usage({"stream", kPaper, "--emulate", "--mode", "pulses"}),
            "trajlab-cli stream: --mode pulses: must be ticks or knots");
  EXPECT_EQ(usage({"stream", kPaper, "--to", "tcp://127.0.0.1:1", "--", "--fast"}),
            "trajlab-cli stream: options after -- are the emulator's: they need --emulate");
  EXPECT_EQ(usage({"stream", kPaper, "--replay", "x.ticks", "--emulate"}),
            "trajlab-cli stream: --replay FILE streams a saved tick stream: give no SCENARIO");
}

TEST(CliStream, NoControllerIsBadInputNotAHang) {
  const CliResult r = runCoreCli({"stream", kPaper, "--to", "tcp://127.0.0.1:1"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "cannot connect to tcp://127.0.0.1:1: Connection refused\n");
  const CliResult bad = runCoreCli({"stream", kPaper, "--emulate", "--", "--drop", "2"});
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("--drop 2: must be a probability from 0 to 1"), std::string::npos)
      << bad.err;
}

// One minute at a 1 ms period: 60 000 ticks, fifteen times the buffer, without an underrun, as
// fast as the emulator goes. (The same minute in real time is a wall-clock outcome, a host keeping
// up with the clock: it runs in the long runs,
// LongRun.AOneMinuteRealTimeStreamRunsWithoutUnderrun.)
TEST(CliStream, AOneMinuteStreamRunsWithoutUnderrun) {
  const CliResult r =
      runCoreCli({"stream", kPaper, "--emulate", "--json", "--set", "timing.mode=duration", "--set",
                  "timing.duration=60", "--", "--fast"});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  const json report = reportOf(r);
  EXPECT_TRUE(report.value("ok", false)) << report.dump();
  EXPECT_EQ(report["underruns"], 0);  // resends: see ThePaperExampleStreamsExactlyInEitherMode
  EXPECT_NE(r.err.find("ticks executed 60000;"), std::string::npos) << r.err;
}

// One host at a time: a second host is told so, and the first one's run is not disturbed.
TEST(CliStream, ASecondHostIsRefusedClearly) {
  EmulatorProcess emulator({"--listen", "tcp://127.0.0.1:0"}, "listening on ");
  const std::string address = emulator.where();
  CliResult firstHost;
  std::thread stream([&] {
    firstHost = runCoreCli({"stream", kPaper, "--to", address, "--json"});
  });
  // The first host holds the controller once its session is configured (the emulator logs it).
  EXPECT_TRUE(emulator.waitForLog("-> Configured", kHangMs)) << emulator.log();
  const CliResult second = runCoreCli({"stream", kPaper, "--to", address});
  stream.join();
  EXPECT_EQ(second.code, 1);
  EXPECT_EQ(second.err, "the controller on " + address +
                            " turned this host away: it serves one host at a time (is another "
                            "host connected?)\n");
  EXPECT_EQ(firstHost.code, 0) << firstHost.err;
  expectExact(reportOf(firstHost));
}

// A host that connects as soon as the previous one left used to be turned away ("serves one host
// at a time") when the emulator had not yet seen the previous close: it is now served.
TEST(CliStream, AHostThatComesRightAfterThePreviousOneIsServed) {
  EmulatorProcess emulator({"--listen", "tcp://127.0.0.1:0"}, "listening on ");
  for (int run = 0; run < 3; ++run) {
    const CliResult r = runCoreCli({"stream", kPaper, "--to", emulator.where(), "--json"});
    ASSERT_EQ(r.code, 0) << "run " << run << ": " << r.err;
    expectExact(reportOf(r));
  }
}

// trajlab-ctl-sim on a pseudo-terminal, a host on its slave as a serial port.
TEST(CliStream, BothModesStreamOverAPseudoTerminal) {
  EmulatorProcess emulator({"--pty", "--fast"}, "pty ");
  for (const char* mode : {"ticks", "knots"}) {
    const CliResult r =
        runCoreCli({"stream", kPaper, "--to", "serial:" + emulator.where() + "@115200", "--mode",
                    mode, "--json"});
    EXPECT_EQ(r.code, 0) << r.err;
    expectExact(reportOf(r));
  }
  emulator.stop();
  EXPECT_NE(emulator.log().find("ticks executed 6344;"), std::string::npos) << emulator.log();
}

}  // namespace
}  // namespace trajlab
