// The controller link for a long time (not in ctest: ./trajlab.sh long-runs, or
// build/bin/long_run_tests): one clean minute in real time without an underrun; then consecutive one-minute real-time streams of the paper example against
// one trajlab-ctl-sim under 5 % drop + 5 % corrupt both ways and a disconnect every 5 minutes, for
// TRAJLAB_LONG_MINUTES minutes (default 30). Every run ends exact (exit 0, the controller's pulse
// counts equal the plan's) or in a reported safe stop (exit 3, the fault named); the emulator's
// memory, sampled after every run, stays flat.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "emulator/emulator_process.h"
#include "support/cli_run.h"

namespace trajlab {
namespace {

using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

double minutes() {
  const char* text = std::getenv("TRAJLAB_LONG_MINUTES");
  return text ? std::atof(text) : 30.0;
}

// One minute at a 1 ms period in real time: 60 000 ticks, fifteen times the buffer, and the host
// keeps up with the controller's clock (a wall-clock outcome, so not in ctest's suite).
TEST(LongRun, AOneMinuteRealTimeStreamRunsWithoutUnderrun) {
  const CliResult r = runCli({"stream", kPaper, "--emulate", "--json", "--set",
                              "timing.mode=duration", "--set", "timing.duration=60"});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  const json report = json::parse(r.out, nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << r.out << r.err;
  EXPECT_TRUE(report.value("ok", false)) << report.dump();
  EXPECT_EQ(report["underruns"], 0);
  EXPECT_NE(r.err.find("ticks executed 60000;"), std::string::npos) << r.err;
}

TEST(LongRun, HalfAnHourOfStreamingUnderFaultsEndsExactOrInAReportedSafeStop) {
  EmulatorProcess emulator({"--listen", "tcp://127.0.0.1:0", "--drop", "0.05", "--corrupt", "0.05",
                            "--disconnect-every", "300", "--quiet"},
                           "listening on ");
  const Clock::time_point end =
      Clock::now() + std::chrono::milliseconds(static_cast<long>(minutes() * 60'000));
  long first = -1, low = 0, high = 0;
  int runs = 0, exact = 0, stopped = 0;
  while (Clock::now() < end) {
    const CliResult r =
        runCli({"stream", kPaper, "--to", emulator.where(), "--json", "--set",
                "timing.mode=duration", "--set", "timing.duration=60", "--link-timeout", "1000"});
    ++runs;
    const json report = json::parse(r.out, nullptr, false);
    ASSERT_FALSE(report.is_discarded()) << "run " << runs << ": " << r.out << r.err;
    if (r.code == 0) {
      ++exact;
      EXPECT_EQ(report["expected_pulses"], report["controller_pulses"]) << report.dump();
    } else {
      ++stopped;
      EXPECT_EQ(r.code, 3) << "run " << runs << ": " << r.err;
      EXPECT_FALSE(report.value("faults", json::array()).empty() && !report.contains("error"))
          << "run " << runs << ": a stop must name its fault: " << report.dump();
    }
    // The emulator's memory after each run (the first run sets its working size).
    ASSERT_TRUE(emulator.running());
    const long rss = emulator.rssKiB();
    if (first < 0) first = low = high = rss;
    low = std::min(low, rss);
    high = std::max(high, rss);
    std::printf("run %d: exit %d, emulator %ld KiB%s\n", runs, r.code, rss,
                r.code ? (" — " + report.value("error", std::string())).c_str() : "");
    std::fflush(stdout);
  }
  std::printf("%d runs in %.1f min: %d exact, %d safe stops; emulator RSS %ld … %ld KiB (first %ld)\n",
              runs, minutes(), exact, stopped, low, high, first);
  EXPECT_GT(exact, 0);
  EXPECT_LE(high - first, first / 10) << "the emulator's memory grew";
}

}  // namespace
}  // namespace trajlab
