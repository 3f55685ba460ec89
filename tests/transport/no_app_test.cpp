// The transport without a QCoreApplication (this binary creates none): TCP links, the listeners
// and LocalEmulator work quietly in the main thread and in a std::thread; a serial link works
// everywhere but Qt warns unless its thread has an event dispatcher (a QThread), as serial_link.h
// says.

#include <gtest/gtest.h>

#include <QThread>
#include <thread>

#include "link_checks.h"
#include "qt_messages.h"
#include "support/built_program.h"
#include "support/error_of.h"
#include "transport/link_listener.h"
#include "transport/link_open.h"
#include "transport/local_emulator.h"

namespace trajlab {
namespace {

class NoApplicationTest : public QtQuietTest {};

const Bytes kBytes = {0x00, 0xFF, 0x11, 0x13, '\r', '\n'};

// Host → controller → host over a TCP listener, the host connecting by name. Returns what came
// back, or the Error's message.
std::string tcpRoundTrip() {
  try {
    Listener listener = Listener::listenTcp();
    const std::string port = listener.address().substr(listener.address().rfind(':') + 1);
    const auto host = openLink("tcp://localhost:" + port, kTestDeadlineMs);
    const auto controller = listener.accept(kTestDeadlineMs);
    if (!controller) return "no controller link";
    host->write(kBytes);
    controller->write(readCount(*controller, kBytes.size()));
    return readCount(*host, kBytes.size()) == kBytes ? "ok" : "bytes differ";
  } catch (const Error& e) {
    return e.what();
  }
}

// The same over a pseudo-terminal, the host on its slave as a serial port.
std::string ptyRoundTrip() {
  try {
    Listener listener = Listener::openPty();
    const auto host = openLink("serial:" + listener.address(), kTestDeadlineMs);
    const auto controller = listener.accept(0);
    if (!controller) return "no controller link";
    host->write(kBytes);
    controller->write(readCount(*controller, kBytes.size()));
    return readCount(*host, kBytes.size()) == kBytes ? "ok" : "bytes differ";
  } catch (const Error& e) {
    return e.what();
  }
}

TEST_F(NoApplicationTest, TcpInTheMainThread) {
  EXPECT_EQ(tcpRoundTrip(), "ok");
  std::string address;
  {
    const Listener closedAgain = Listener::listenTcp();
    address = closedAgain.address();
  }
  EXPECT_EQ(errorOf([&] { openLink(address, kTestDeadlineMs); }),
            "cannot connect to " + address + ": Connection refused");
}

TEST_F(NoApplicationTest, TcpInAStdThread) {
  std::string result;
  std::thread([&] { result = tcpRoundTrip(); }).join();
  EXPECT_EQ(result, "ok");
}

TEST_F(NoApplicationTest, SerialInAQThread) {
  std::string result;
  std::unique_ptr<QThread> thread(QThread::create([&] { result = ptyRoundTrip(); }));
  thread->start();
  thread->wait();
  EXPECT_EQ(result, "ok");
}

TEST_F(NoApplicationTest, LocalEmulator) {
  setenv("TRAJLAB_CTL_SIM", builtProgram("fake_ctl_sim").c_str(), 1);
  LocalEmulator emulator({"--mode", "echo"});
  const auto link = openLink(emulator.address(), kTestDeadlineMs);
  link->write(kBytes);
  EXPECT_EQ(readCount(*link, kBytes.size()), kBytes);
  emulator.stop();
  EXPECT_EQ(emulator.output().rfind("fake: echoed 6 bytes\n", 0), 0u) << emulator.output();
  unsetenv("TRAJLAB_CTL_SIM");
}

// Observed with Qt 6.4: the link works, but QSerialPort's socket notifiers warn in a thread
// without an event dispatcher (here the main thread with no QCoreApplication), on open and writes.
TEST(NoApplication, SerialInTheMainThreadWorksButQtWarns) {
  takeQtMessages();
  EXPECT_EQ(ptyRoundTrip(), "ok");
  const std::vector<std::string> messages = takeQtMessages();
  EXPECT_FALSE(messages.empty());
  for (const std::string& message : messages)
    EXPECT_EQ(message, "QSocketNotifier: Can only be used with threads started with QThread");
}

}  // namespace
}  // namespace trajlab

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  trajlab::recordQtMessages();
  return RUN_ALL_TESTS();
}
