// The Controller dock against a real trajlab-ctl-sim (run by the dock's own "Start local
// emulator"): streams of the paper's scenario that end at exactly the planned counts in tick and
// knot mode, a job the controller's axes cannot follow (refused with core's exact message, nothing
// sent), Stop and E-stop during a real-time stream, bad addresses, the scenario edited while
// streaming, Export ticks…, and the dock in the window. Every wait is for a condition, at most
// kHangMs; a test that acts during a real-time stream streams a motion of minutes, so that however
// slow the machine the stream is still under way when it acts.

#include <gtest/gtest.h>
#include <qcustomplot.h>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "common/error.h"
#include "common/resource_dir.h"
#include "controller/controller_panel.h"
#include "controller/link_form.h"
#include "controller/stream_gauges.h"
#include "controller/stream_plot.h"
#include "host/stream_job.h"
#include "io/tick_file.h"
#include "plan/method.h"
#include "project/project.h"
#include "scenario/scenario_file.h"
#include "screenshot.h"
#include "support/built_program.h"
#include "support/hang_deadline.h"
#include "transport/link_address.h"
#include "transport/local_emulator.h"
#include "window/dialogs.h"
#include "window/main_window.h"

namespace trajlab {
namespace {

constexpr int kWaitMs = kHangMs;  // the longest any wait here may take [ms]
const QString kPaper = QString::fromStdString(paperExampleFile());

using Phase = ControllerPanel::Phase;
const QString kFaultRed = "#b00020";  // the colour of a fault in the result line

// The emulator the build made, unless the environment names another.
void useBuiltEmulator() {
  if (qEnvironmentVariableIsEmpty("TRAJLAB_CTL_SIM"))
    qputenv("TRAJLAB_CTL_SIM", builtProgram("trajlab-ctl-sim").c_str());
}

// What makeStreamJob says of `scenario` on `hello` ("" when it makes a job).
std::string refusalOf(const Scenario& scenario, const StreamSettings& settings,
                      const Hello& hello) {
  try {
    makeStreamJob(scenario, settings, hello);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// `project`'s motion made two minutes long: a real-time stream of it is under way for that long
// (the paper example takes 3.2 s, which a loaded machine can spend before a test acts).
void makeTheMotionLong(Project& project) {
  Scenario s = project.scenario();
  s.timing.mode = TimingSpec::Mode::Duration;
  s.timing.duration = 120;
  project.edit(s, "two minutes");
}

// trajlab-ctl-sim with `arguments`, started apart from the dock (so that a test can kill it);
// `where`: its first line after `prefix`, which the line must begin with.
void startEmulatorProcess(QProcess& emulator, const QStringList& arguments, const QString& prefix,
                          QString* where) {
  emulator.start(QString::fromStdString(LocalEmulator::programPath()), arguments);
  ASSERT_TRUE(emulator.waitForStarted(kWaitMs)) << emulator.errorString().toStdString();
  ASSERT_TRUE(QTest::qWaitFor([&] { return emulator.canReadLine(); }, kWaitMs));
  const QString line = QString::fromUtf8(emulator.readLine()).trimmed();
  ASSERT_TRUE(line.startsWith(prefix)) << line.toStdString();
  *where = line.mid(prefix.size());
}

// trajlab-ctl-sim in real time on a free TCP port; `address` is where it listens.
void startOwnEmulator(QProcess& emulator, QString* address) {
  startEmulatorProcess(emulator, {"--listen", "tcp://127.0.0.1:0", "--quiet"}, "listening on ",
                       address);
}

// Connects `panel`, as a user does, to an emulator of its own (startOwnEmulator).
void connectToOwnEmulator(ControllerPanel* panel, QProcess& emulator) {
  QString address;
  ASSERT_NO_FATAL_FAILURE(startOwnEmulator(emulator, &address));
  panel->linkForm()->setTcp(address);
  QTest::mouseClick(panel->connectButton(), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel->isConnected(); }, kWaitMs))
      << panel->linkForm()->problem().toStdString();
}

// Connects `panel` to an emulator of its own, streams the project's motion (make it long) until
// the controller runs with entries in its buffer, and kills the emulator: the link lost
// mid-stream. `executed`: the ticks the gauges showed executed just before.
void loseTheLinkMidStream(ControllerPanel* panel, QProcess& emulator, std::uint32_t* executed) {
  ASSERT_NO_FATAL_FAILURE(connectToOwnEmulator(panel, emulator));
  QTest::mouseClick(panel->streamButton(), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor(
      [&] {
        return panel->state() == ControllerState::Running &&
               panel->gauges()->bufferBar()->value() > 0;
      },
      kWaitMs));
  *executed = panel->gauges()->ticksLabel()->text().section(' ', 0, 0).toUInt();
  emulator.kill();
  ASSERT_TRUE(emulator.waitForFinished(kWaitMs));
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel->phase() == Phase::LinkLost; }, kWaitMs))
      << panel->resultText().toStdString();
}

// The gauges as they are without a stream on the link: nothing of a controller shown.
void expectBlankGauges(const ControllerPanel* panel) {
  const StreamGauges* gauges = panel->gauges();
  EXPECT_FALSE(panel->state().has_value());
  EXPECT_EQ(gauges->stateLabel()->text(), "—");
  EXPECT_EQ(gauges->bufferBar()->value(), 0);
  EXPECT_EQ(gauges->bufferBar()->format(), "—");
  EXPECT_EQ(gauges->ticksLabel()->text(), "—");
  EXPECT_FALSE(gauges->tickRate().has_value());
}

class ControllerPanelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    useBuiltEmulator();
    project.load(kPaper);
    panel = std::make_unique<ControllerPanel>(&project);
    panel->resize(640, 1000);
    panel->show();
  }

  // Starts the dock's emulator (fast or in real time, with `options`) and waits until the dock is
  // connected to it.
  void startEmulator(bool fast, const QString& options = {}) {
    panel->fastBox()->setChecked(fast);
    panel->emulatorOptionsField()->setText(options);
    QTest::mouseClick(panel->emulatorButton(), Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor([&] { return panel->isConnected(); }, kWaitMs))
        << panel->linkForm()->problem().toStdString();
    ASSERT_TRUE(panel->hello().has_value());
  }

  void useALongMotion() { makeTheMotionLong(project); }

  // Picks the mode (and knot space) as a user does.
  void chooseMode(StreamMode mode, KnotSpace space = KnotSpace::Joint) {
    panel->modeBox()->setCurrentIndex(panel->modeBox()->findData(static_cast<int>(mode)));
    panel->spaceBox()->setCurrentIndex(panel->spaceBox()->findData(static_cast<int>(space)));
  }

  // Clicks Stream and waits for the report.
  StreamReport streamToTheEnd() {
    QSignalSpy finished(panel.get(), &ControllerPanel::streamFinished);
    QTest::mouseClick(panel->streamButton(), Qt::LeftButton);
    EXPECT_TRUE(finished.wait(kWaitMs)) << panel->resultText().toStdString();
    return panel->report().value_or(StreamReport{});
  }

  // Stops the emulator and waits for its totals.
  QString stopEmulator() {
    QTest::mouseClick(panel->emulatorButton(), Qt::LeftButton);
    EXPECT_TRUE(QTest::qWaitFor([&] { return !panel->emulatorRunning(); }, kWaitMs));
    return panel->emulatorLog();
  }

  // An ok stream in `mode`: the report, the text, the gauges and both curves agree with core.
  void expectOkStream(StreamMode mode, KnotSpace space) {
    startEmulator(true);
    chooseMode(mode, space);
    const StreamReport report = streamToTheEnd();
    ASSERT_TRUE(report.ok) << report.error;
    StreamSettings settings;
    settings.mode = mode;
    settings.space = space;
    const StreamJob expected =
        makeStreamJob(loadScenario(kPaper.toStdString()), settings, *panel->hello());
    const auto counts = expected.expectedPulses();
    EXPECT_EQ(report.controllerPulses, counts);
    EXPECT_EQ(report.expectedPulses, counts);
    EXPECT_EQ(panel->resultText().section('\n', 0, 0),
              QString("ok: the controller ended at [%1, %2] pulses, as planned")
                  .arg(counts[0])
                  .arg(counts[1]));
    EXPECT_EQ(panel->state(), ControllerState::Stopped);
    EXPECT_EQ(panel->gauges()->stateLabel()->text(), "Stopped");
    const QString ticks = QString::number(expected.ticks.pulses.size());
    EXPECT_TRUE(panel->gauges()->ticksLabel()->text().startsWith(ticks + " / " + ticks))
        << panel->gauges()->ticksLabel()->text().toStdString();
    // The curves end where the counts do [°].
    for (int axis = 0; axis < 2; ++axis) {
      const double degPerPulse = 180 / std::numbers::pi / expected.ticks.pulsesPerRad[axis];
      const QCPGraph* commanded = panel->plot()->commanded(axis);
      const QCPGraph* reported = panel->plot()->reported(axis);
      ASSERT_EQ(commanded->dataCount(), static_cast<int>(expected.ticks.pulses.size()) + 1);
      EXPECT_DOUBLE_EQ((commanded->data()->constEnd() - 1)->value, counts[axis] * degPerPulse);
      EXPECT_DOUBLE_EQ(commanded->data()->constBegin()->value,
                       expected.ticks.startPulses[axis] * degPerPulse);
      ASSERT_GT(reported->dataCount(), 0);
      EXPECT_DOUBLE_EQ((reported->data()->constEnd() - 1)->value, counts[axis] * degPerPulse);
    }
    // The emulator's totals agree.
    const QString log = stopEmulator();
    EXPECT_TRUE(log.contains(QString("final pulses [%1, %2]").arg(counts[0]).arg(counts[1])))
        << log.toStdString();
  }

  Project project;
  std::unique_ptr<ControllerPanel> panel;
};

TEST_F(ControllerPanelTest, TickModeEndsAtThePlannedCounts) {
  expectOkStream(StreamMode::Ticks, KnotSpace::Joint);
}

TEST_F(ControllerPanelTest, JointKnotModeEndsAtThePlannedCounts) {
  expectOkStream(StreamMode::Knots, KnotSpace::Joint);
}

TEST_F(ControllerPanelTest, CartesianKnotModeEndsAtThePlannedCounts) {
  expectOkStream(StreamMode::Knots, KnotSpace::Cartesian);
}

// Streams one after the other on one connection are each executed: ticks, then knots (a second
// session's CONFIG used to be taken for a resend: acknowledged, not executed, reported "ok").
TEST_F(ControllerPanelTest, TwoStreamsOnOneConnectionAreBothExecuted) {
  startEmulator(true);
  ASSERT_TRUE(streamToTheEnd().ok) << panel->resultText().toStdString();
  chooseMode(StreamMode::Knots);
  const StreamReport second = streamToTheEnd();
  ASSERT_TRUE(second.ok) << second.error;
  const QString log = stopEmulator();
  // Both configured and both run to the end. (Not "duplicates 0": on a busy machine the host
  // rightly resends a frame whose acknowledgement was late, and CI saw 6.)
  EXPECT_EQ(log.count("-> Configured"), 2) << log.toStdString();
  EXPECT_TRUE(log.contains("ticks executed 6344;")) << log.toStdString();
}

// The HELLO is shown in the controller's units and in the joint's.
TEST_F(ControllerPanelTest, ShowsTheHello) {
  startEmulator(true, "--period-us 2000 --buffer 1000");
  EXPECT_EQ(panel->hello()->timerPeriodUs, 2000u);
  EXPECT_EQ(panel->hello()->bufferCapacity, 1000u);
  const QString hello = panel->helloLabel()->text();
  EXPECT_TRUE(hello.contains("2\u2009000 µs")) << hello.toStdString();
  EXPECT_TRUE(hello.contains("(0.5 kHz)")) << hello.toStdString();
  EXPECT_TRUE(hello.contains("(2 s of ticks)")) << hello.toStdString();
  // 240 000 pulses/s at 31 831 pulses/rad: 7.54 rad/s; 32 000 000 pulses/s²: 1005 rad/s².
  EXPECT_TRUE(hello.contains("(7.54 rad/s)")) << hello.toStdString();
  EXPECT_TRUE(hello.contains("(1005 rad/s²)")) << hello.toStdString();
  // Version 2: its name and the modes it runs.
  EXPECT_TRUE(hello.startsWith("<b>trajlab-ctl-sim</b> · runs <b>ticks, knots</b> · protocol 2"))
      << hello.toStdString();
}

// A tick-only controller (the board, here the emulator playing one): knot mode is refused before
// anything is planned or sent, with the host's words naming the controller and the fix.
TEST_F(ControllerPanelTest, KnotModeToATickOnlyControllerIsRefusedNamingIt) {
  startEmulator(true, "--modes ticks");
  EXPECT_TRUE(panel->helloLabel()->text().contains("runs <b>ticks</b>"));
  panel->modeBox()->setCurrentIndex(1);  // knots
  QTest::mouseClick(panel->streamButton(), Qt::LeftButton);
  ASSERT_TRUE(
      QTest::qWaitFor([&] { return panel->resultText().contains("tick mode only"); }, kWaitMs))
      << panel->resultText().toStdString();
  const std::string result = panel->resultText().toStdString();
  EXPECT_NE(result.find("controller \"trajlab-ctl-sim\" at tcp://127.0.0.1:"), std::string::npos)
      << result;
  EXPECT_NE(result.find("runs tick mode only (HELLO modes = ticks): stream with --mode ticks"),
            std::string::npos)
      << result;
  EXPECT_FALSE(panel->isStreaming());
  stopEmulator();
}

// A controller whose axes are too slow for the plan: core's refusal, exactly, and nothing sent.
TEST_F(ControllerPanelTest, RefusedJobShowsTheExactErrorAndSendsNothing) {
  startEmulator(true, "--max-rate 10000");
  const std::string expected =
      refusalOf(loadScenario(kPaper.toStdString()), StreamSettings{}, *panel->hello());
  ASSERT_NE(expected, "");
  QSignalSpy refused(panel.get(), &ControllerPanel::jobRefused);
  QTest::mouseClick(panel->streamButton(), Qt::LeftButton);
  ASSERT_TRUE(refused.wait(kWaitMs));
  EXPECT_EQ(refused.first().first().toString().toStdString(), expected);
  EXPECT_EQ(panel->resultText().section('\n', 0, 0).toStdString(), expected);
  EXPECT_TRUE(panel->resultText().contains("Nothing was sent"));
  EXPECT_FALSE(panel->report().has_value());
  EXPECT_TRUE(panel->streamButton()->isEnabled());
  // The controller never saw a CONFIG: no session, no tick.
  const QString log = stopEmulator();
  EXPECT_FALSE(log.contains("Configured")) << log.toStdString();
  EXPECT_TRUE(log.contains("ticks executed 0;")) << log.toStdString();
}

// Stop during a real-time stream: the axes ramp down, the controller ends Stopped, and the report
// says it stopped before the end.
TEST_F(ControllerPanelTest, StopDuringARealTimeStreamEndsStopped) {
  useALongMotion();
  startEmulator(false);
  QSignalSpy finished(panel.get(), &ControllerPanel::streamFinished);
  QTest::mouseClick(panel->streamButton(), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor(
      [&] {
        return panel->state() == ControllerState::Running && panel->stopButton()->isEnabled();
      },
      kWaitMs));
  // The window is not blocked: progress arrives while streaming, with a tick rate. (Not asked to
  // be near 1 kHz: CI's busy sanitizer tree measured 69 Hz in the first second; and waited for,
  // not asserted at its first value: under stress-ng two progress samples can fall in one
  // period, a rate of 0.)
  ASSERT_TRUE(QTest::qWaitFor(
      [&] {
        const std::optional<double> rate = panel->gauges()->tickRate();
        return rate && *rate > 0;
      },
      kWaitMs));
  QTest::mouseClick(panel->stopButton(), Qt::LeftButton);
  ASSERT_TRUE(finished.wait(kWaitMs));
  const StreamReport report = *panel->report();
  EXPECT_FALSE(report.ok);
  EXPECT_EQ(panel->state(), ControllerState::Stopped);
  EXPECT_EQ(panel->gauges()->stateLabel()->text(), "Stopped");
  EXPECT_TRUE(report.faults.empty());
  EXPECT_TRUE(panel->resultText().startsWith("stopped at tick ")) << report.error;
  EXPECT_TRUE(panel->resultText().contains("(STOP)")) << report.error;
  EXPECT_EQ(panel->resultText().section('\n', 0, 0).toStdString(), report.error);
}

// E-stop: a safe ramp down, then Faulted, and the fault is shown, not dropped.
TEST_F(ControllerPanelTest, EstopShowsTheFault) {
  useALongMotion();
  startEmulator(false);
  QSignalSpy finished(panel.get(), &ControllerPanel::streamFinished);
  QTest::mouseClick(panel->streamButton(), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel->state() == ControllerState::Running; }, kWaitMs));
  QTest::mouseClick(panel->estopButton(), Qt::LeftButton);
  ASSERT_TRUE(finished.wait(kWaitMs));
  EXPECT_FALSE(panel->report()->ok);
  EXPECT_EQ(panel->state(), ControllerState::Faulted);
  EXPECT_TRUE(panel->resultText().startsWith("the controller stopped safely after a fault: Estop"))
      << panel->resultText().toStdString();
  EXPECT_TRUE(panel->resultText().contains("\nfaults: Estop")) << panel->resultText().toStdString();
}

// The scenario is copied when Stream is pressed: an edit during the stream changes nothing in it.
TEST_F(ControllerPanelTest, EditingTheScenarioWhileStreamingDoesNotChangeTheStream) {
  startEmulator(false);
  const StreamJob planned =
      makeStreamJob(loadScenario(kPaper.toStdString()), StreamSettings{}, *panel->hello());
  QSignalSpy finished(panel.get(), &ControllerPanel::streamFinished);
  QTest::mouseClick(panel->streamButton(), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel->state() == ControllerState::Running; }, kWaitMs));
  Scenario edited = project.scenario();
  edited.timing.speed *= 0.5;
  edited.planner.method = Method::Lspb;
  project.edit(edited, "slower");
  ASSERT_TRUE(finished.wait(kWaitMs));
  ASSERT_TRUE(panel->report()->ok) << panel->report()->error;
  EXPECT_EQ(panel->report()->controllerPulses, planned.expectedPulses());
  EXPECT_EQ(panel->job()->ticks, planned.ticks);
}

// A malformed address is refused under the field with parseLinkAddress's words; an address with
// nobody there says so; neither crashes nor connects.
TEST_F(ControllerPanelTest, BadAddressesShowTheirErrors) {
  const auto refusal = [](const std::string& address) {
    try {
      parseLinkAddress(address);
    } catch (const Error& e) {
      return QString::fromStdString(e.what());
    }
    return QString();
  };
  // TCP without a port (the default field, left empty).
  QTest::mouseClick(panel->connectButton(), Qt::LeftButton);
  EXPECT_EQ(panel->linkForm()->problem(), refusal("tcp://127.0.0.1:"));
  EXPECT_FALSE(panel->linkForm()->problem().isEmpty());
  // A port out of range, typed and submitted with Enter.
  panel->linkForm()->tcpField()->setText("127.0.0.1:70000");
  QTest::keyClick(panel->linkForm()->tcpField(), Qt::Key_Return);
  EXPECT_EQ(panel->linkForm()->problem(), refusal("tcp://127.0.0.1:70000"));
  // Serial with a bad baud.
  panel->linkForm()->setSerial("/dev/ttyS0", 115200);
  panel->linkForm()->baudField()->setText("12x");
  QTest::mouseClick(panel->connectButton(), Qt::LeftButton);
  EXPECT_EQ(panel->linkForm()->problem(), refusal("serial:/dev/ttyS0@12x"));
  EXPECT_TRUE(panel->linkForm()->problem().contains("baud \"12x\""))
      << panel->linkForm()->problem().toStdString();
  // A device that does not exist: openLink's error, from the link's thread.
  panel->linkForm()->setSerial("/dev/trajlab-no-such-tty", 9600);
  QTest::mouseClick(panel->connectButton(), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !panel->linkForm()->problem().isEmpty(); }, kWaitMs));
  EXPECT_EQ(panel->linkForm()->problem(),
            "cannot open serial:/dev/trajlab-no-such-tty@9600: No such file or directory");
  EXPECT_FALSE(panel->isConnected());
  EXPECT_TRUE(panel->connectButton()->isEnabled());
  EXPECT_FALSE(panel->streamButton()->isEnabled());
}

// Serial: the emulator on a pseudo-terminal (not listed, so typed), opened by the link's thread.
TEST_F(ControllerPanelTest, SerialOverAPseudoTerminalEndsAtThePlannedCounts) {
  QProcess emulator;
  QString device;
  ASSERT_NO_FATAL_FAILURE(
      startEmulatorProcess(emulator, {"--pty", "--fast", "--quiet"}, "pty ", &device));
  ASSERT_TRUE(device.startsWith("/dev/")) << device.toStdString();
  panel->linkForm()->setSerial(device, 115200);
  QTest::mouseClick(panel->connectButton(), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel->isConnected(); }, kWaitMs))
      << panel->linkForm()->problem().toStdString();
  const StreamReport report = streamToTheEnd();
  EXPECT_TRUE(report.ok) << report.error;
  EXPECT_EQ(report.controllerPulses,
            makeStreamJob(project.scenario(), StreamSettings{}, *panel->hello()).expectedPulses());
  EXPECT_TRUE(panel->resultText().startsWith("ok: ")) << panel->resultText().toStdString();
  QTest::mouseClick(panel->disconnectButton(), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !panel->isConnected(); }, kWaitMs));
  emulator.closeWriteChannel();  // its end
  EXPECT_TRUE(emulator.waitForFinished(kWaitMs));
}

// An emulator program that is not there: LocalEmulator's message, shown; nothing connects.
TEST_F(ControllerPanelTest, AMissingEmulatorIsExplained) {
  const QByteArray built = qgetenv("TRAJLAB_CTL_SIM");
  qputenv("TRAJLAB_CTL_SIM", "/nonexistent/trajlab-ctl-sim");
  QTest::mouseClick(panel->emulatorButton(), Qt::LeftButton);
  const bool told = QTest::qWaitFor(
      [&] { return panel->emulatorStatusLabel()->text().startsWith("cannot start"); }, kWaitMs);
  qputenv("TRAJLAB_CTL_SIM", built);
  ASSERT_TRUE(told) << panel->emulatorStatusLabel()->text().toStdString();
  EXPECT_TRUE(panel->emulatorStatusLabel()->text().startsWith(
      "cannot start the controller emulator /nonexistent/trajlab-ctl-sim: "));
  EXPECT_FALSE(panel->emulatorRunning());
  EXPECT_FALSE(panel->isConnected());
  EXPECT_TRUE(panel->emulatorButton()->isEnabled());
}

// The simulated board is the local controller's other choice: the button says so, "fast" (the
// emulator's) is off for it, and a board program that is not there is explained by name.
TEST_F(ControllerPanelTest, TheSimulatedBoardIsTheOtherLocalControllerAndAMissingOneIsExplained) {
  EXPECT_EQ(panel->emulatorButton()->text(), "Start local emulator");
  EXPECT_TRUE(panel->fastBox()->isEnabled());
  panel->localKindBox()->setCurrentIndex(1);
  EXPECT_EQ(panel->emulatorButton()->text(), "Start simulated board");
  EXPECT_FALSE(panel->fastBox()->isEnabled());
  const QByteArray built = qgetenv("TRAJLAB_AVR_SIM");
  qputenv("TRAJLAB_AVR_SIM", "/nonexistent/trajlab-avr-sim");
  QTest::mouseClick(panel->emulatorButton(), Qt::LeftButton);
  const bool told = QTest::qWaitFor(
      [&] { return panel->emulatorStatusLabel()->text().startsWith("cannot start"); }, kWaitMs);
  qputenv("TRAJLAB_AVR_SIM", built);
  ASSERT_TRUE(told) << panel->emulatorStatusLabel()->text().toStdString();
  const std::string status = panel->emulatorStatusLabel()->text().toStdString();
  EXPECT_EQ(status.rfind("cannot start the simulated board /nonexistent/trajlab-avr-sim: ", 0), 0u)
      << status;
  EXPECT_NE(status.find("(set TRAJLAB_AVR_SIM to the program's path)"), std::string::npos)
      << status;
  EXPECT_FALSE(panel->emulatorRunning());
  EXPECT_TRUE(panel->localKindBox()->isEnabled());
}

// Issue 22: the dock starts the simulated board (the firmware in simavr on a pty), connects to it
// over its serial address and streams the paper example: ok at the planned counts, and the
// STEP/DIR pins the simulator counted equal them too.
TEST_F(ControllerPanelTest, StreamsThePaperExampleToTheSimulatedBoardPinForPin) {
  const std::string program = builtProgram("trajlab-avr-sim");
  if (!QFile::exists(QString::fromStdString(program)))
    GTEST_SKIP() << "no simavr in this build: " << program;
  qputenv("TRAJLAB_AVR_SIM", program.c_str());
  QTemporaryDir folder;
  const QString reportFile = folder.filePath("board.json");
  panel->localKindBox()->setCurrentIndex(1);
  panel->emulatorOptionsField()->setText("--report " + reportFile);
  QTest::mouseClick(panel->emulatorButton(), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel->isConnected(); }, kWaitMs))
      << panel->emulatorStatusLabel()->text().toStdString();
  EXPECT_TRUE(panel->emulatorStatusLabel()->text().startsWith("simulated board running on serial:"))
      << panel->emulatorStatusLabel()->text().toStdString();
  ASSERT_TRUE(panel->hello().has_value());
  EXPECT_EQ(panel->hello()->name, "mega2560-ramps");
  EXPECT_TRUE(panel->helloLabel()->text().contains("runs <b>ticks</b>"));

  const StreamReport report = streamToTheEnd();
  ASSERT_TRUE(report.ok) << report.error;
  EXPECT_EQ(report.controllerPulses, report.expectedPulses);
  EXPECT_TRUE(panel->resultText().startsWith("ok: ")) << panel->resultText().toStdString();

  // Stopped, the simulator writes what the pins did.
  stopEmulator();
  QFile file(reportFile);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly)) << reportFile.toStdString();
  const nlohmann::json pins = nlohmann::json::parse(file.readAll().toStdString());
  EXPECT_EQ(pins.at("pulses").at(0).get<std::int64_t>(), report.expectedPulses[0]);
  EXPECT_EQ(pins.at("pulses").at(1).get<std::int64_t>(), report.expectedPulses[1]);
  EXPECT_EQ(pins.at("late_steps").get<long>(), 0);
  qunsetenv("TRAJLAB_AVR_SIM");
}

// Stopping the emulator closes our link to it first: "not connected", not a lost link; its totals
// are shown.
TEST_F(ControllerPanelTest, StoppingTheEmulatorDisconnectsQuietly) {
  startEmulator(true);
  const QString log = stopEmulator();
  EXPECT_FALSE(panel->isConnected());
  EXPECT_EQ(panel->linkStatusLabel()->text(), "not connected");
  EXPECT_TRUE(log.contains("totals: ")) << log.toStdString();
  EXPECT_TRUE(panel->emulatorStatusLabel()->text().startsWith("emulator stopped; totals: "));
}

// A controller that goes away between streams is noticed: the dock says the link closed and why.
TEST_F(ControllerPanelTest, AControllerThatGoesAwayIsNoticed) {
  QProcess emulator;
  ASSERT_NO_FATAL_FAILURE(connectToOwnEmulator(panel.get(), emulator));
  emulator.closeWriteChannel();  // it exits
  ASSERT_TRUE(emulator.waitForFinished(kWaitMs));
  ASSERT_TRUE(QTest::qWaitFor([&] { return !panel->isConnected(); }, kWaitMs));
  EXPECT_TRUE(panel->linkStatusLabel()->text().startsWith("disconnected: link tcp://"))
      << panel->linkStatusLabel()->text().toStdString();
  EXPECT_TRUE(panel->connectButton()->isEnabled());
  EXPECT_FALSE(panel->streamButton()->isEnabled());
}

// Export ticks… makes the job of the scenario as it is and hands it to the window.
TEST_F(ControllerPanelTest, ExportTicksHandsOverTheJob) {
  startEmulator(true);
  QSignalSpy requested(panel.get(), &ControllerPanel::exportTicksRequested);
  QTest::mouseClick(panel->exportButton(), Qt::LeftButton);
  ASSERT_TRUE(requested.wait(kWaitMs));
  const auto job = requested.first().first().value<std::shared_ptr<const StreamJob>>();
  ASSERT_NE(job, nullptr);
  EXPECT_EQ(job->ticks, makeStreamJob(project.scenario(), StreamSettings{}, *panel->hello()).ticks);
}

// Issue 21: after the link was lost mid-stream the gauges kept the controller's last "Running"
// and a half-full buffer. Without a link no controller's state is known: they are blank, and the
// end is the lost link's, in red.
TEST_F(ControllerPanelTest, ALostLinkBlanksTheRunningStateAndTheBufferGauge) {
  useALongMotion();
  QProcess emulator;
  std::uint32_t executed = 0;
  ASSERT_NO_FATAL_FAILURE(loseTheLinkMidStream(panel.get(), emulator, &executed));
  expectBlankGauges(panel.get());
  EXPECT_TRUE(panel->linkStatusLabel()->text().startsWith("disconnected: "))
      << panel->linkStatusLabel()->text().toStdString();
  ASSERT_TRUE(panel->report().has_value());
  EXPECT_FALSE(panel->report()->ok);
  EXPECT_TRUE(panel->resultText().startsWith("link lost")) << panel->resultText().toStdString();
  EXPECT_TRUE(panel->resultLabel()->styleSheet().contains(kFaultRed));
  EXPECT_TRUE(panel->connectButton()->isEnabled());
  EXPECT_FALSE(panel->streamButton()->isEnabled());
  EXPECT_FALSE(panel->stopButton()->isEnabled());
  EXPECT_FALSE(panel->estopButton()->isEnabled());
}

// Issue 21: a connect that failed after a lost link left the last "Running" and buffer shown.
TEST_F(ControllerPanelTest, AFailedConnectShowsNoControllerState) {
  useALongMotion();
  QProcess emulator;
  std::uint32_t executed = 0;
  ASSERT_NO_FATAL_FAILURE(loseTheLinkMidStream(panel.get(), emulator, &executed));
  // Nobody listens where the killed emulator did.
  QTest::mouseClick(panel->connectButton(), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !panel->linkForm()->problem().isEmpty(); }, kWaitMs));
  EXPECT_EQ(panel->phase(), Phase::Idle);
  EXPECT_EQ(panel->linkStatusLabel()->text(), "not connected");
  expectBlankGauges(panel.get());
  EXPECT_FALSE(panel->streamButton()->isEnabled());
  EXPECT_TRUE(panel->connectButton()->isEnabled());
}

// Issue 21: a new link showed the last link's stream (its state, buffer, ticks, result). It
// starts blank.
TEST_F(ControllerPanelTest, ANewLinkStartsWithBlankGaugesAndNoResult) {
  startEmulator(true);
  ASSERT_TRUE(streamToTheEnd().ok) << panel->resultText().toStdString();
  EXPECT_EQ(panel->gauges()->stateLabel()->text(), "Stopped");
  EXPECT_GT(panel->gauges()->bufferBar()->maximum(), 1);
  stopEmulator();
  startEmulator(true);
  EXPECT_EQ(panel->phase(), Phase::Connected);
  expectBlankGauges(panel.get());
  EXPECT_FALSE(panel->report().has_value());
  EXPECT_EQ(panel->resultText(), "");
  EXPECT_TRUE(panel->streamButton()->isEnabled());
}

// Issue 21: a STOP the user asked for was shown in the red of a fault. The controller at rest on
// it is neutral; an E-stop (the controller faults) stays red.
TEST_F(ControllerPanelTest, ARequestedStopIsShownNeutralNotInTheRedOfAFault) {
  useALongMotion();
  startEmulator(false);
  for (const bool estop : {false, true}) {
    SCOPED_TRACE(estop ? "E-stop" : "Stop");
    QSignalSpy finished(panel.get(), &ControllerPanel::streamFinished);
    QTest::mouseClick(panel->streamButton(), Qt::LeftButton);
    ASSERT_TRUE(
        QTest::qWaitFor([&] { return panel->state() == ControllerState::Running; }, kWaitMs));
    QTest::mouseClick(estop ? panel->estopButton() : panel->stopButton(), Qt::LeftButton);
    EXPECT_EQ(panel->phase(), estop ? Phase::Estopping : Phase::Stopping);
    EXPECT_FALSE(panel->resultLabel()->styleSheet().contains(kFaultRed));
    ASSERT_TRUE(finished.wait(kWaitMs));
    EXPECT_FALSE(panel->report()->ok);
    EXPECT_EQ(panel->state(), estop ? ControllerState::Faulted : ControllerState::Stopped);
    EXPECT_EQ(panel->resultLabel()->styleSheet().contains(kFaultRed), estop)
        << panel->resultText().toStdString();
    EXPECT_FALSE(panel->resultLabel()->styleSheet().contains("#1b7d2b"));  // nor ok's green
  }
}

// Issue 21: Export ticks… was greyed once the link was lost, so the run could not be saved. It
// hands over the run's job and the ticks the controller acknowledged: at least those it executed,
// fewer than the run's; the result line says it is a partial run.
TEST_F(ControllerPanelTest, ExportTicksAfterALostLinkHandsOverThePartialRun) {
  useALongMotion();
  QProcess emulator;
  std::uint32_t executed = 0;
  ASSERT_NO_FATAL_FAILURE(loseTheLinkMidStream(panel.get(), emulator, &executed));
  ASSERT_TRUE(panel->exportButton()->isEnabled());
  QSignalSpy requested(panel.get(), &ControllerPanel::exportTicksRequested);
  QTest::mouseClick(panel->exportButton(), Qt::LeftButton);
  ASSERT_EQ(requested.count(), 1);
  const auto job = requested.first().at(0).value<std::shared_ptr<const StreamJob>>();
  const auto ticks = requested.first().at(1).value<std::size_t>();
  ASSERT_EQ(job, panel->job());
  EXPECT_GE(ticks, executed);
  EXPECT_GT(ticks, 0u);
  EXPECT_LT(ticks, job->ticks.pulses.size());
  EXPECT_TRUE(panel->resultText().contains(
      QString("Export ticks… saves the %1 of %2 ticks the controller acknowledged: a partial run.")
          .arg(ticks)
          .arg(job->ticks.pulses.size())))
      << panel->resultText().toStdString();
}

// Destroying the dock mid-stream ends the stream (E-stop) and the emulator at once.
TEST_F(ControllerPanelTest, DestroyingThePanelWhileStreamingEndsPromptly) {
  useALongMotion();
  startEmulator(false);
  QTest::mouseClick(panel->streamButton(), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel->state() == ControllerState::Running; }, kWaitMs));
  // Promptly: not at the end of the two-minute motion (the only bound asked, so that a loaded
  // machine cannot fail it).
  const auto start = std::chrono::steady_clock::now();
  panel.reset();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(kHangMs));
}

// --- In the window ---

// Answers the file dialog with a file of its folder.
struct ExportDialogs : Dialogs {
  QString file;
  std::vector<QString> errors;
  void error(QWidget*, const QString& title, const QString& text) override {
    errors.push_back(title + "\n" + text);
  }
  QString saveFileName(QWidget*, const QString&, const QString&, const QString&) override {
    return file;
  }
};

std::unique_ptr<MainWindow> controllerWindow(ExportDialogs** dialogs) {
  useBuiltEmulator();
  auto window = std::make_unique<MainWindow>(
      MainWindow::Options{.useSettings = false, .simulateTableAlways = false});
  auto answers = std::make_unique<ExportDialogs>();
  *dialogs = answers.get();
  window->setDialogs(std::move(answers));
  window->resize(1400, 900);
  window->show();
  EXPECT_TRUE(window->raiseDock("controller"));
  QApplication::processEvents();
  return window;
}

// The dock is reachable from the View menu, and Export ticks… saves through the window's dialog.
TEST(ControllerWindow, DockInTheViewMenuExportsTicks) {
  ExportDialogs* dialogs = nullptr;
  const auto window = controllerWindow(&dialogs);
  auto* dock = window->findChild<QDockWidget*>("controller");
  ASSERT_NE(dock, nullptr);
  // The panel scrolls in its dock.
  auto* scroll = qobject_cast<QScrollArea*>(dock->widget());
  ASSERT_NE(scroll, nullptr);
  EXPECT_EQ(scroll->widget(), window->controller());
  bool inViewMenu = false;
  for (QAction* menu : window->menuBar()->actions())
    if (menu->menu() && menu->text() == "&View")
      for (QAction* a : menu->menu()->actions()) inViewMenu |= a == dock->toggleViewAction();
  EXPECT_TRUE(inViewMenu);

  ControllerPanel* panel = window->controller();
  panel->fastBox()->setChecked(true);
  panel->startEmulator();
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel->isConnected(); }, kWaitMs));
  QTemporaryDir dir;
  dialogs->file = dir.filePath("ticks.csv");
  QSignalSpy requested(panel, &ControllerPanel::exportTicksRequested);
  QTest::mouseClick(panel->exportButton(), Qt::LeftButton);
  ASSERT_TRUE(requested.wait(kWaitMs));
  EXPECT_TRUE(dialogs->errors.empty());
  EXPECT_EQ(loadTickStream(dialogs->file.toStdString()), panel->job()->ticks);
}

// Issue 21 in the window: the partial run of a lost link saved, as far as the controller
// acknowledged it, and the status bar says it is partial (the file format has no comments).
TEST(ControllerWindow, ExportTicksAfterALostLinkSavesThePartialRunAndSaysSo) {
  ExportDialogs* dialogs = nullptr;
  const auto window = controllerWindow(&dialogs);
  makeTheMotionLong(*window->project());
  ControllerPanel* panel = window->controller();
  QProcess emulator;
  std::uint32_t executed = 0;
  ASSERT_NO_FATAL_FAILURE(loseTheLinkMidStream(panel, emulator, &executed));
  QTemporaryDir dir;
  dialogs->file = dir.filePath("partial.csv");
  QSignalSpy requested(panel, &ControllerPanel::exportTicksRequested);
  QTest::mouseClick(panel->exportButton(), Qt::LeftButton);
  ASSERT_EQ(requested.count(), 1);
  const auto ticks = requested.first().at(1).value<std::size_t>();
  EXPECT_TRUE(dialogs->errors.empty());
  const TickStream saved = loadTickStream(dialogs->file.toStdString());
  EXPECT_EQ(saved, panel->job()->ticks.first(ticks));
  EXPECT_LT(saved.pulses.size(), panel->job()->ticks.pulses.size());
  EXPECT_EQ(window->statusBar()->currentMessage(),
            QString("Exported %1: a partial run, the %2 of %3 ticks the controller acknowledged")
                .arg(dialogs->file)
                .arg(ticks)
                .arg(panel->job()->ticks.pulses.size()));
}

// The dock in the window at a classroom projector's 1366×768, in its phases: idle, running,
// stopped (on the user's STOP) and after the link was lost. Written to $TRAJLAB_SCREENSHOT_DIR
// when it is set (to look at them).
TEST(ControllerWindow, ScreenshotsOfThePhasesAt1366x768) {
  ExportDialogs* dialogs = nullptr;
  const auto window = controllerWindow(&dialogs);
  window->resize(1366, 768);
  makeTheMotionLong(*window->project());
  ControllerPanel* panel = window->controller();
  saveScreenshot(window.get(), "controller-1366-idle.png");
  QProcess emulator;
  ASSERT_NO_FATAL_FAILURE(connectToOwnEmulator(panel, emulator));
  QSignalSpy finished(panel, &ControllerPanel::streamFinished);
  QTest::mouseClick(panel->streamButton(), Qt::LeftButton);
  ASSERT_TRUE(
      QTest::qWaitFor([&] { return panel->plot()->reported(0)->dataCount() > 12; }, kWaitMs));
  saveScreenshot(window.get(), "controller-1366-running.png");
  QTest::mouseClick(panel->stopButton(), Qt::LeftButton);
  ASSERT_TRUE(finished.wait(kWaitMs));
  saveScreenshot(window.get(), "controller-1366-stopped.png");
  QTest::mouseClick(panel->streamButton(), Qt::LeftButton);
  ASSERT_TRUE(
      QTest::qWaitFor([&] { return panel->plot()->reported(0)->dataCount() > 12; }, kWaitMs));
  emulator.kill();
  ASSERT_TRUE(emulator.waitForFinished(kWaitMs));
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel->phase() == Phase::LinkLost; }, kWaitMs));
  saveScreenshot(window.get(), "controller-1366-link-lost.png");
}

// Screenshots of the dock in the window: mid-stream (real time) and after, and at the dock's
// smallest size. Written to $TRAJLAB_SCREENSHOT_DIR when it is set (to look at them).
TEST(ControllerWindow, Screenshots) {
  ExportDialogs* dialogs = nullptr;
  const auto window = controllerWindow(&dialogs);
  ControllerPanel* panel = window->controller();
  panel->startEmulator();
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel->isConnected(); }, kWaitMs));
  QSignalSpy finished(panel, &ControllerPanel::streamFinished);
  QTest::mouseClick(panel->streamButton(), Qt::LeftButton);
  ASSERT_TRUE(
      QTest::qWaitFor([&] { return panel->plot()->reported(0)->dataCount() > 12; }, kWaitMs));
  saveScreenshot(window.get(), "controller-window-streaming.png");
  saveScreenshot(panel, "controller-dock-streaming.png");
  ASSERT_TRUE(finished.wait(kWaitMs));
  saveScreenshot(panel, "controller-dock-done.png");
  // The dock undocked at its smallest size.
  auto* dock = window->findChild<QDockWidget*>("controller");
  dock->setFloating(true);
  dock->resize(dock->minimumSizeHint());
  saveScreenshot(dock, "controller-dock-minimum.png");
}

}  // namespace
}  // namespace trajlab
