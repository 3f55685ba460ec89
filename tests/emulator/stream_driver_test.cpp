// The one stream driver (transport/stream_driver.h) the CLI and the window share, against the real
// trajlab-ctl-sim: the window's sessions used to run without the serial line's byte rate the CLI
// allowed for; now both get it from the address, and both see where a session ended.

#include <gtest/gtest.h>

#include <QCoreApplication>

#include "emulator/emulator_process.h"
#include "host/stream_job.h"
#include "scenario/scenario.h"
#include "transport/stream_driver.h"

namespace trajlab {
namespace {

// The paper example streamed through `driver`; the last progress it reported into `last`.
StreamReport streamPaper(StreamDriver& driver, StreamProgress& last) {
  const StreamJob job = makeStreamJob(paperExample(), {}, driver.hello());
  return driver.stream(
      job, [&](const StreamProgress& p) { last = p; }, nullptr);
}

TEST(StreamDriver, ASerialLinesByteRateIsAllowedForAndTheLastProgressIsTheEnd) {
  int argc = 1;
  char name[] = "stream_driver_test";
  char* argv[] = {name, nullptr};
  const QCoreApplication application(argc, argv);  // a serial port's notifiers need one
  EmulatorProcess emulator({"--pty", "--fast", "--quiet"}, "pty ");
  HostOptions options;
  options.ackTimeoutMs = 321;
  StreamDriver driver("serial:" + emulator.where() + "@115200", options, 3000);
  EXPECT_EQ(driver.options().linkBytesPerS, 11520);  // 10 bits a byte
  EXPECT_EQ(driver.options().ackTimeoutMs, 321);     // the rest as given
  StreamProgress last;
  const StreamReport report = streamPaper(driver, last);
  ASSERT_TRUE(report.ok) << report.error;
  EXPECT_EQ(last.executedTicks, last.ticks);
  EXPECT_EQ(last.ticks, 3172u);
}

TEST(StreamDriver, ATcpLinkHasNoLineRateAndSessionsFollowOneAnother) {
  EmulatorProcess emulator({"--listen", "tcp://127.0.0.1:0", "--fast", "--quiet"}, "listening on ");
  StreamDriver driver(emulator.where(), HostOptions{}, 3000);
  EXPECT_EQ(driver.name(), emulator.where());
  EXPECT_EQ(driver.options().linkBytesPerS, HostOptions{}.linkBytesPerS);
  for (int session = 0; session < 2; ++session) {
    SCOPED_TRACE(session);
    StreamProgress last;
    const StreamReport report = streamPaper(driver, last);
    ASSERT_TRUE(report.ok) << report.error;
    EXPECT_EQ(last.executedTicks, 3172u);
    driver.drain();
  }
}

TEST(StreamDriver, AnAddressThatIsNoLinkIsTheAddresssError) {
  try {
    StreamDriver driver("serial:/dev/ttyS0@12x", HostOptions{}, 3000);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("baud \"12x\""), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace trajlab
