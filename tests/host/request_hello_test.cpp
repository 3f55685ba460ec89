// requestHello against scripted controllers: a HELLO that breaks the spec's rules is refused
// naming the controller, the field, the value and the rule (a buffer of 0 entries used to hold
// the host forever waiting for credit), and another protocol version is named as such before
// its fields are read.

#include <gtest/gtest.h>

#include <thread>

#include "emulator/controller.h"
#include "host/host_loop.h"
#include "support/error_of.h"
#include "support/memory_link.h"
#include "support/scripted_controller.h"

namespace trajlab {
namespace {

// What requestHello makes of a controller announcing `hello`: "" when it takes it.
std::string helloRefusal(const Hello& hello) {
  auto [hostEnd, controllerEnd] = MemoryLink::pair();
  ScriptedController controller(hello, {});
  std::atomic<bool> stop{false};
  std::thread server([&] { serveScripted(*controllerEnd, controller, stop); });
  FrameLink link(*hostEnd);
  const std::string refusal = errorOf([&] { requestHello(link); });
  stop = true;
  server.join();
  return refusal;
}

TEST(RequestHello, AHelloThatBreaksTheRulesIsRefusedNamingTheController) {
  Hello empty = emulatedHardware();
  empty.bufferCapacity = 0;
  EXPECT_EQ(helloRefusal(empty),
            "refused the HELLO of the controller on memory:host: HELLO: buffer_capacity = 0, must "
            "be at least 1 entry");
  EXPECT_EQ(helloRefusal(emulatedHardware()), "");
}

TEST(RequestHello, AnotherProtocolVersionIsNamedBeforeItsFieldsAreRead) {
  Hello other = emulatedHardware();
  other.protocolVersion = 2;
  other.timerPeriodUs = 0;  // what version 1 refuses: version 2 may mean something else by it
  EXPECT_EQ(helloRefusal(other),
            "the controller on memory:host speaks protocol version 2, TrajLab speaks version 1");
}

}  // namespace
}  // namespace trajlab
