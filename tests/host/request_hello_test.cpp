// requestHello against scripted controllers: a HELLO that breaks the spec's rules is refused
// naming the controller, the field, the value and the rule (a buffer of 0 entries used to hold
// the host forever waiting for credit), and a protocol version other than 1 and 2 is named as such
// before its fields are read.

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

// A host accepts HELLO versions 1 and 2 and refuses any other by name (spec, Versions), before
// the fields that version may mean otherwise are read.
TEST(RequestHello, AnotherProtocolVersionIsNamedBeforeItsFieldsAreRead) {
  Hello other = emulatedHardware();
  other.protocolVersion = 3;
  other.timerPeriodUs = 0;  // what versions 1 and 2 refuse: version 3 may mean something else
  EXPECT_EQ(helloRefusal(other),
            "refused the HELLO of the controller on memory:host: HELLO: protocol_version = 3, "
            "must be 1 or 2 (the versions TrajLab speaks)");
  Hello one = emulatedHardware();
  one.protocolVersion = 1;
  EXPECT_EQ(helloRefusal(one), "");
}

}  // namespace
}  // namespace trajlab
