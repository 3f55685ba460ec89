// trajlab-avr-sim as a program, on a tiny test firmware of its own (pin_test_firmware.c: echo on
// USART0, 100 periods of steps from a 'g'): the address first, the bytes both ways, the steps
// counted on the pins with their widths and DIR setup, the timer ISR's load, the E-stop input,
// the end by the host's close or SIGTERM, and the errors for a bad command line or firmware.

#include <gtest/gtest.h>

#include "avr_sim_process.h"
#include "board_sim/avr_sim_command.h"
#include "common/error.h"
#include "raw_port.h"
#include "support/program_run.h"

namespace trajlab {
namespace {

using json = nlohmann::json;

const std::string kPinFirmware = builtProgram("board_sim_pin_test.elf");

// Sends "hello g" and waits for its echo.
void echoAndGo(RawPort& port) {
  port.write("hello g");
  EXPECT_TRUE(port.readUntil([](const auto& r) { return r.size() >= 7; }, kHangMs));
  EXPECT_EQ(std::string(port.received.begin(), port.received.end()), "hello g");
}

TEST(AvrSimProgram, TheHostsBytesEchoAndThePinsAreCounted) {
  AvrSimProcess sim(kPinFirmware);
  {
    RawPort port(sim.device());
    ASSERT_TRUE(port.isOpen());
    echoAndGo(port);
    // The 100 periods take 0.1 s of the board's time: a byte after them is echoed only when
    // the firmware is back to its loop; the count is what the test waits for.
    port.write("x");
    EXPECT_TRUE(port.readUntil([](const auto& r) { return r.size() >= 8; }, kHangMs));
    ::usleep(200000);  // the report counts what happened by the close: the run is 0.1 s
  }
  ASSERT_TRUE(sim.waitForEnd()) << sim.err();
  EXPECT_EQ(sim.exitCode(), 0) << sim.err();
  const json r = sim.report();
  EXPECT_EQ(r["ended"], "the host closed the port");
  EXPECT_TRUE(r["host_left"].get<bool>());
  EXPECT_EQ(r["pulses"], json::array({300, -100})) << r.dump();
  // 2 µs pulses (_delay_us(2) and the port writes around it), DIR set 10 µs before the first.
  EXPECT_GE(r["min_step_width_us"].get<double>(), 2.0);
  EXPECT_LT(r["min_step_width_us"].get<double>(), 3.0);
  EXPECT_GE(r["min_dir_setup_us"].get<double>(), 10.0);
  EXPECT_EQ(r["isr_vectors"], json::array({"TIMER1_COMPA"}));
  EXPECT_GT(r["isr_load"].get<double>(), 0.0);
  EXPECT_LT(r["isr_load"].get<double>(), 0.2);
  EXPECT_GT(r["isr_cycles_per_step"].get<double>(), 0.0);
  EXPECT_TRUE(r["interrupt_load"].contains("USART0_RX")) << r.dump();
  EXPECT_EQ(r["stop"], nullptr);
}

TEST(AvrSimProgram, TheEstopInputStopsTheSteps) {
  // 20 ms after the first step: before the 100 periods are through.
  AvrSimProcess sim(kPinFirmware, {"--estop-at", "0.02"});
  {
    RawPort port(sim.device());
    echoAndGo(port);
    ::usleep(300000);
  }
  ASSERT_TRUE(sim.waitForEnd()) << sim.err();
  const json r = sim.report();
  const int steps = r["pulses"][0].get<int>();
  EXPECT_GT(r["estop_at_s"].get<double>(), 0.0);
  EXPECT_LT(steps, 300) << r.dump();
  EXPECT_EQ(r["pulses"][1].get<int>() * -3, steps - steps % 3) << r.dump();
}

TEST(AvrSimProgram, SigtermEndsItWithTheReport) {
  AvrSimProcess sim(kPinFirmware);
  sim.stop();
  EXPECT_EQ(sim.exitCode(), 0) << sim.err();
  const json r = sim.report();
  EXPECT_EQ(r["ended"], "stopped by a signal");
  EXPECT_EQ(r["pulses"], json::array({0, 0}));
  EXPECT_EQ(r["host_connected_at_s"], nullptr);
}

TEST(AvrSimProgram, ABadFirmwareIsNamed) {
  ProgramRun run = runProgram("trajlab-avr-sim", {"--firmware", "/nonexistent/x.elf", "--pty"});
  EXPECT_EQ(run.code(), 1);
  EXPECT_EQ(run.lastErrorLine(),
            "trajlab-avr-sim: cannot read firmware /nonexistent/x.elf: No such file or directory");
  EXPECT_EQ(run.out, "");
  TestFolder folder;
  const std::string text = folder.file("x.elf");
  writeFileAtomically(text, "not an elf at all, just text\n");
  run = runProgram("trajlab-avr-sim", {"--firmware", text, "--pty"});
  EXPECT_EQ(run.code(), 1);
  EXPECT_EQ(run.lastErrorLine(), "trajlab-avr-sim: firmware " + text + ": not an ELF file");
  const std::string host = builtProgram("trajlab-avr-sim");
  run = runProgram("trajlab-avr-sim", {"--firmware", host, "--pty"});
  EXPECT_EQ(run.code(), 1);
  EXPECT_EQ(run.lastErrorLine(),
            "trajlab-avr-sim: firmware " + host + ": an ELF for machine 62, must be an AVR (83)");
}

TEST(AvrSimProgram, ABadCommandLineIsNamed) {
  const auto refused = [](const std::vector<std::string>& arguments) {
    const ProgramRun run = runProgram("trajlab-avr-sim", arguments);
    EXPECT_EQ(run.code(), 2);
    return run.lastErrorLine();
  };
  EXPECT_EQ(refused({}),
            "trajlab-avr-sim: give --pty: the board's serial port is served on a pseudo-terminal");
  EXPECT_EQ(refused({"--pty", "--estop-at", "-1"}),
            "trajlab-avr-sim: --estop-at -1: must be a number of seconds from 0 to 86400");
  EXPECT_EQ(refused({"--pty", "--estop-at", "soon"}),
            "trajlab-avr-sim: --estop-at soon: must be a number of seconds from 0 to 86400");
  EXPECT_EQ(refused({"--pty", "--report"}),
            "trajlab-avr-sim: --report: needs a value (see --help)");
  EXPECT_EQ(refused({"--pty", "--ptty"}), "trajlab-avr-sim: unknown option --ptty (see --help)");
  const ProgramRun help = runProgram("trajlab-avr-sim", {"--help"});
  EXPECT_EQ(help.code(), 0);
  EXPECT_EQ(help.out, avrSimUsage());
}

TEST(AvrSimProgram, TheDefaultFirmwareIsBesideTheProgram) {
  EXPECT_EQ(defaultFirmware("/opt/trajlab/bin"), "/opt/trajlab/bin/firmware/trajlab-mega2560.elf");
  EXPECT_EQ(parseAvrSimCommand({"--pty"}).board.firmware, "");
}

}  // namespace
}  // namespace trajlab
