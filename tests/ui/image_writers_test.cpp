// The window's image writers say why they cannot write: an export (File ▸ Export plots/canvas)
// on a full device used to show "FILE: Unknown error" or nothing at all (the SVG and PDF writers
// reported no errors), and `trajlab --screenshot X.svg` printed "cannot write X.svg" with no
// reason. The screenshot runs the real trajlab in a child process.

#include <QProcess>
#include <cstring>

#include "support/device_node.h"
#include "support/hang_deadline.h"
#include "support/program_run.h"
#include "window_fixture.h"

namespace trajlab {
namespace {

// Exports through the File menu's `action` into a device like /dev/full (always full; in the test's
// folder, support/device_node.h); the dialog names the file and the reason, the device stays.
void expectFullDeviceReported(MainWindow& window, RecordingDialogs& dialogs, const QString& action,
                              const QString& what, const QString& file) {
  SCOPED_TRACE(file.toStdString());
  ASSERT_TRUE(makeDeviceNode(file.toStdString(), MemoryDevice::Full));
  QAction* exportAction = menuAction(window, "&File", action);
  ASSERT_NE(exportAction, nullptr);
  dialogs.errors.clear();
  dialogs.saveAnswer = file;
  exportAction->trigger();
  dialogs.saveAnswer.clear();
  ASSERT_EQ(dialogs.errors.size(), 1u);
  EXPECT_EQ(dialogs.errors[0].toStdString(), "Cannot export the " + what.toStdString() +
                                                 "\ncannot write " + file.toStdString() +
                                                 ": No space left on device");
  EXPECT_TRUE(isCharacterDevice(file.toStdString()));
}

TEST_F(WindowTest, AnExportOnAFullDeviceSaysWhy) {
  for (const char* name : {"plots.svg", "plots.pdf", "plots.png"})
    expectFullDeviceReported(*window, *dialogs, "Export &plots (PNG/PDF/SVG)…", "plots",
                             dir.filePath(name));
  expectFullDeviceReported(*window, *dialogs, "Export ca&nvas (PNG/PDF/SVG)…", "canvas",
                           dir.filePath("canvas.svg"));
}

TEST(Writers, TheScreenshotSaysWhyItCannotBeWritten) {
  const QTemporaryDir dir;
  qputenv("TRAJLAB_RECOVERY_DIR", dir.filePath("recovery").toLocal8Bit());
  // Not a PNG: refused before the window is made.
  const std::string svg = dir.filePath("shot.svg").toStdString();
  const ProgramRun asSvg = runProgram("trajlab", {"--screenshot", svg});
  EXPECT_EQ(asSvg.code(), 2) << asSvg.err;
  EXPECT_EQ(asSvg.lastErrorLine(), "trajlab: --screenshot " + svg +
                                       ": unknown image format '.svg' (a screenshot is a PNG: use "
                                       ".png)");
  // No such folder.
  const std::string nowhere = "/nonexistent-trajlab-folder/shot.png";
  const ProgramRun missing = runProgram("trajlab", {"--screenshot", nowhere});
  EXPECT_EQ(missing.code(), 1) << missing.err;
  EXPECT_EQ(missing.lastErrorLine(),
            "trajlab: cannot write " + nowhere + ": No such file or directory");
  // A file size limit: reported, the old screenshot kept, no temporary.
  const QString shot = dir.filePath("shot.png");
  writeFile(shot, "old");
  const ProgramRun limited =
      runProgram("trajlab", {"--screenshot", shot.toStdString()}, {1024, ""});
  EXPECT_EQ(limited.code(), 1) << "status " << limited.status << ": " << limited.err;
  EXPECT_EQ(limited.lastErrorLine(),
            "trajlab: cannot write " + shot.toStdString() +
                ": File too large (the file size limit, ulimit -f, is 1024 bytes)");
  EXPECT_EQ(readFile(shot), "old");
  EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{"shot.png"});
  qunsetenv("TRAJLAB_RECOVERY_DIR");
}

// The signal mask `field` ("SigIgn", "SigCgt") of process `pid` in /proc, 0 when unreadable.
unsigned long long signalMask(qint64 pid, const QString& field) {
  QFile status(QString("/proc/%1/status").arg(pid));
  if (!status.open(QIODevice::ReadOnly)) return 0;
  for (const QByteArray& line : status.readAll().split('\n'))
    if (line.startsWith(field.toLatin1() + ":"))
      return line.mid(field.size() + 1).trimmed().toULongLong(nullptr, 16);
  return 0;
}

bool has(unsigned long long mask, int signal) {
  return (mask >> (signal - 1)) & 1;
}

// The window ends by none of SIGPIPE (a FIFO's reader gone: the export reports "Broken pipe") and
// SIGXFSZ (a file size limit: reported as above), and removes its temporaries on the others.
TEST(Writers, TheWindowIgnoresSigpipeAndSigxfszAndCatchesTheEndingSignals) {
  const QTemporaryDir dir;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("TRAJLAB_RECOVERY_DIR", dir.filePath("recovery"));
  env.insert("XDG_CONFIG_HOME", dir.filePath("config"));
  QProcess gui;
  gui.setProcessEnvironment(env);
  gui.start(QString::fromStdString(builtProgram("trajlab")), QStringList{});
  ASSERT_TRUE(gui.waitForStarted(kHangMs));
  // Its main sets the signals first: wait until the handlers are there.
  QElapsedTimer clock;
  clock.start();
  while (!has(signalMask(gui.processId(), "SigCgt"), SIGQUIT) && clock.elapsed() < kHangMs)
    QTest::qWait(20);
  const unsigned long long ignored = signalMask(gui.processId(), "SigIgn");
  const unsigned long long caught = signalMask(gui.processId(), "SigCgt");
  gui.kill();
  gui.waitForFinished(kHangMs);
  EXPECT_TRUE(has(ignored, SIGPIPE));
  EXPECT_TRUE(has(ignored, SIGXFSZ));
  for (int signal : {SIGHUP, SIGINT, SIGQUIT, SIGTERM, SIGUSR1, SIGUSR2, SIGALRM})
    EXPECT_TRUE(has(caught, signal)) << strsignal(signal);
}

}  // namespace
}  // namespace trajlab
