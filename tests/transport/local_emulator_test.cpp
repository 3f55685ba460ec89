// LocalEmulator with a fake trajlab-ctl-sim (fake_ctl_sim.cpp, chosen with TRAJLAB_CTL_SIM): the
// address it prints, bytes echoed over the link, its output, stopping, and each start failure's
// exact message.

#include "transport/local_emulator.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <regex>

#include "link_checks.h"
#include "qt_messages.h"
#include "support/built_program.h"
#include "support/error_of.h"
#include "transport/link_open.h"

namespace trajlab {
namespace {

const std::string kFake = builtProgram("fake_ctl_sim");
const std::string kExpected = "\"listening on tcp://HOST:PORT\"";

class LocalEmulatorTest : public QtQuietTest {
 protected:
  void SetUp() override {
    QtQuietTest::SetUp();
    setenv("TRAJLAB_CTL_SIM", kFake.c_str(), 1);
  }
  void TearDown() override {
    unsetenv("TRAJLAB_CTL_SIM");
    QtQuietTest::TearDown();
  }
};

bool holds(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(LocalEmulatorTest, ProgramPath) {
  EXPECT_EQ(LocalEmulator::programPath(), kFake);
  unsetenv("TRAJLAB_CTL_SIM");
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe");
  EXPECT_EQ(LocalEmulator::programPath(), (self.parent_path() / "trajlab-ctl-sim").string());
  setenv("TRAJLAB_CTL_SIM", "", 1);
  EXPECT_EQ(LocalEmulator::programPath(), (self.parent_path() / "trajlab-ctl-sim").string());
}

TEST_F(LocalEmulatorTest, EchoesOverItsAddressAndGivesItsOutput) {
  LocalEmulator emulator({"--mode", "echo"});
  EXPECT_EQ(emulator.program(), kFake);
  EXPECT_TRUE(std::regex_match(emulator.address(), std::regex("tcp://127\\.0\\.0\\.1:[1-9][0-9]*")))
      << emulator.address();
  EXPECT_TRUE(emulator.running());

  const auto link = openLink(emulator.address(), kTestDeadlineMs);
  const Bytes bytes = {0x00, 0xFF, 0x11, 0x13, '\r', '\n'};
  link->write(bytes);
  EXPECT_EQ(readCount(*link, bytes.size()), bytes);
  EXPECT_TRUE(holds(emulator.output(), "fake: arguments --mode echo --listen tcp://127.0.0.1:0\n"))
      << emulator.output();

  link->close();
  emulator.stop();
  EXPECT_FALSE(emulator.running());
  const std::string output = emulator.output();
  EXPECT_EQ(output.rfind("fake: echoed 6 bytes\nfake: arguments --mode echo", 0), 0u) << output;
  EXPECT_TRUE(holds(output, "fake: stdin closed\n")) << output;
  EXPECT_FALSE(holds(output, "listening on")) << output;
  emulator.stop();  // twice: harmless
}

// A terminal's Ctrl+C reaches its foreground process group: the emulator of `stream --emulate`
// used to be in it, and ended the link at the first Ctrl+C, which is the host's STOP. It runs in
// a process group of its own (its stdin's end still stops it).
TEST_F(LocalEmulatorTest, ItRunsInAProcessGroupOfItsOwn) {
  LocalEmulator emulator({"--mode", "group"});
  emulator.stop();
  EXPECT_EQ(emulator.output(), "fake: in a process group of its own\nfake: arguments --mode group "
                               "--listen tcp://127.0.0.1:0\n");
}

TEST_F(LocalEmulatorTest, StopTerminatesAProgramThatIgnoresItsStdin) {
  LocalEmulator emulator({"--mode", "ignore-stdin"});
  emulator.stop();
  EXPECT_FALSE(emulator.running());
  EXPECT_TRUE(holds(emulator.output(), "fake: terminated\n")) << emulator.output();
}

TEST_F(LocalEmulatorTest, DestructionStopsIt) {
  std::string address;
  {
    const LocalEmulator emulator;
    address = emulator.address();
  }
  EXPECT_EQ(errorOf([&] { openLink(address, kTestDeadlineMs); }),
            "cannot connect to " + address + ": Connection refused");
}

TEST_F(LocalEmulatorTest, GarbageInsteadOfTheAddress) {
  EXPECT_EQ(errorOf([] {
              LocalEmulator emulator({"--mode", "garbage"});
            }),
            "controller emulator " + kFake + " printed \"hello there\" where " + kExpected +
                " belongs; its stderr: \"fake: arguments --mode garbage --listen "
                "tcp://127.0.0.1:0\"");
}

TEST_F(LocalEmulatorTest, ExitBeforeTheAddress) {
  EXPECT_EQ(errorOf([] {
              LocalEmulator emulator({"--mode", "exit"});
            }),
            "controller emulator " + kFake + " exited with code 3 before it printed " + kExpected +
                "; its stderr: \"fake: arguments --mode exit --listen tcp://127.0.0.1:0\"");
}

TEST_F(LocalEmulatorTest, NoAddressWithinTheTimeout) {
  EXPECT_EQ(errorOf([] {
              LocalEmulator emulator({"--mode", "silent"}, 1500);
            }),
            "controller emulator " + kFake + " did not print " + kExpected +
                " within 1.5 s; its stderr: \"fake: arguments --mode silent --listen "
                "tcp://127.0.0.1:0\"");
}

TEST_F(LocalEmulatorTest, MissingProgram) {
  setenv("TRAJLAB_CTL_SIM", "/nonexistent/trajlab-ctl-sim", 1);
  EXPECT_EQ(errorOf([] { LocalEmulator emulator; }),
            "cannot start the controller emulator /nonexistent/trajlab-ctl-sim: execvp: No such "
            "file or directory (set TRAJLAB_CTL_SIM to the program's path)");
}

}  // namespace
}  // namespace trajlab
