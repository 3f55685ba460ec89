// trajlab-ctl-sim's command line: every option reaches the emulator, every bad value is refused
// with the option, the value and the rule.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "emulator/controller.h"
#include "emulator/emulator_options.h"
#include "support/error_of.h"

namespace trajlab {
namespace {

TEST(EmulatorOptions, EveryOptionReachesTheEmulator) {
  const EmulatorCommand c = parseEmulatorCommand({"--listen",
                                                  "tcp://0.0.0.0:4000",
                                                  "--fast",
                                                  "--drop",
                                                  "0.1",
                                                  "--corrupt=0.25",
                                                  "--delay",
                                                  "5",
                                                  "--disconnect-after",
                                                  "30",
                                                  "--stall",
                                                  "700",
                                                  "--stall-after",
                                                  "9",
                                                  "--seed",
                                                  "18446744073709551615",
                                                  "--period-us",
                                                  "2000",
                                                  "--buffer",
                                                  "512",
                                                  "--pulses-per-rad",
                                                  "100",
                                                  "--max-rate",
                                                  "5000",
                                                  "--max-accel",
                                                  "90000",
                                                  "--modes",
                                                  "ticks",
                                                  "--simulate",
                                                  "a.json",
                                                  "--quiet"});
  EXPECT_EQ(c.listen, "tcp://0.0.0.0:4000");
  EXPECT_TRUE(c.options.fast);
  EXPECT_EQ(c.options.faults.drop, 0.1);
  EXPECT_EQ(c.options.faults.corrupt, 0.25);
  EXPECT_EQ(c.options.faults.delayMs, 5);
  EXPECT_EQ(c.options.faults.disconnectAfter, 30);
  EXPECT_EQ(c.options.faults.stallMs, 700);
  EXPECT_EQ(c.options.faults.stallAfter, 9);
  EXPECT_EQ(c.options.faults.seed, 18446744073709551615ull);
  EXPECT_EQ(c.hardware.timerPeriodUs, 2000u);
  EXPECT_EQ(c.hardware.bufferCapacity, 512u);
  EXPECT_EQ(c.hardware.axes[1].pulsesPerRad, 100);
  EXPECT_EQ(c.hardware.axes[0].maxPulseRate, 5000u);
  EXPECT_EQ(c.hardware.axes[1].maxPulseAccel, 90000u);
  EXPECT_EQ(c.hardware.modes, kModeTicks);
  EXPECT_EQ(c.simulate, "a.json");
  EXPECT_TRUE(c.quiet);
  EXPECT_EQ(parseEmulatorCommand({}).hardware, emulatedHardware());
}

TEST(EmulatorOptions, BadValuesAreRefusedWithTheRule) {
  const auto refusal = [](std::vector<std::string> argv) {
    return errorOf([&] { parseEmulatorCommand(argv); });
  };
  EXPECT_EQ(refusal({"--drop", "1.5"}), "--drop 1.5: must be a probability from 0 to 1");
  EXPECT_EQ(refusal({"--drop", "nan"}), "--drop nan: must be a probability from 0 to 1");
  EXPECT_EQ(refusal({"--corrupt", "1e400"}), "--corrupt 1e400: must be a probability from 0 to 1");
  EXPECT_EQ(refusal({"--delay", "-1"}), "--delay -1: must be an integer from 0 to 10000");
  EXPECT_EQ(refusal({"--buffer", "99999999999999999999"}),
            "--buffer 99999999999999999999: must be an integer from 16 to 1000000");
  EXPECT_EQ(refusal({"--seed", "x"}), "--seed x: must be an integer from 0 to 2^64 - 1");
  EXPECT_EQ(refusal({"--stall"}), "--stall needs a value");
  EXPECT_EQ(refusal({"--fast=1"}), "--fast takes no value");
  EXPECT_EQ(refusal({"--dorp", "0.1"}), "unknown option --dorp (see --help)");
  EXPECT_EQ(refusal({"stray"}), "unknown argument stray (see --help)");
  EXPECT_EQ(refusal({"--pty", "--listen", "tcp://127.0.0.1:1"}),
            "--listen and --pty exclude each other: a controller has one link");
  EXPECT_EQ(refusal({"--pulses-per-rad", "0.5"}),
            "--pulses-per-rad 0.5: must be a number from 1 to 1e9 (what a HELLO may announce)");
  EXPECT_EQ(refusal({"--modes", "all"}), "--modes all: must be ticks, knots or both");
}

// --help's defaults are what HELLO announces (they once said 31830.99 while the README said
// 31 831): the resolution to its two decimals and the pulses a turn it comes from.
TEST(EmulatorOptions, TheHelpsDefaultsAreTheHellos) {
  const std::string help = emulatorUsage();
  const Hello hello = emulatedHardware();
  EXPECT_NE(help.find("--pulses-per-rad PPR resolution of both axes [pulses/rad] (default "
                      "31830.99: 200000 a turn)"),
            std::string::npos);
  EXPECT_NEAR(hello.axes[0].pulsesPerRad, 31830.99, 0.005);
  EXPECT_EQ(hello.axes[0].pulsesPerRad, 200000 / (2 * M_PI));
  EXPECT_NE(help.find("(default 1000)\n  --buffer N"), std::string::npos);
  EXPECT_NE(help.find("[entries] (default 4096)"), std::string::npos);
  EXPECT_NE(help.find("[pulses/s] (default 240000)"), std::string::npos);
  EXPECT_NE(help.find("[pulses/s^2] (default 32000000)"), std::string::npos);
}

// An option given twice used to be taken, the last one winning, and `--pty --listen ADDRESS`
// passed when ADDRESS was the default one: both are refused (trajlab-ctl-sim exits 2).
TEST(EmulatorOptions, AnOptionTwiceOrListenWithPtyIsRefused) {
  const auto refusal = [](std::vector<std::string> argv) {
    return errorOf([&] { parseEmulatorCommand(argv); });
  };
  EXPECT_EQ(refusal({"--seed", "1", "--seed", "2"}), "--seed is given twice: give it once");
  EXPECT_EQ(refusal({"--drop=0.1", "--drop", "0.2"}), "--drop is given twice: give it once");
  EXPECT_EQ(refusal({"--fast", "--fast"}), "--fast is given twice: give it once");
  EXPECT_EQ(refusal({"--pty", "--listen", "tcp://127.0.0.1:0"}),
            "--listen and --pty exclude each other: a controller has one link");
  EXPECT_EQ(refusal({"--listen", "tcp://127.0.0.1:0", "--pty"}),
            "--listen and --pty exclude each other: a controller has one link");
}

}  // namespace
}  // namespace trajlab
