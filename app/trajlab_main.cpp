// trajlab: the GUI's thin main.
//   trajlab [FILE]                          opens FILE (default: the paper's example)
//   trajlab --screenshot OUT.png [--view main|3d|compare|stream|sweep|explain|tour] [--time T]
//   [FILE]
//                                           renders the window (or the 3D view alone) at time T
//                                           after loading, with that view's dock raised (tour:
//                                           the guided tour started), writes OUT.png, exits
//   trajlab --set KEY=VALUE… [FILE]          FILE with KEY set as trajlab-cli --set sets it, as one
//                                           unsaved edit (Undo takes it back)
//   trajlab --recovery ask|restore|discard|keep …
//                                           what becomes of unsaved work a TrajLab that did not
//                                           exit cleanly left (default ask; keep with --screenshot)
// The options are read with trajlab-cli's rules (window_options.h): a usage error exits 2.

#include <QFileInfo>
#include <QScreen>
#include <QTimer>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/args.h"
#include "common/error.h"
#include "common/last_resort.h"
#include "common/live_temporaries.h"
#include "common/memory_policy.h"
#include "common/version.h"
#include "last_resort_application.h"
#include "project/planning.h"
#include "project/project.h"
#include "project/recovery_store.h"
#include "scenario/scenario_file.h"
#include "shared/image_export.h"
#include "timeline/timeline.h"
#include "view3d/gl_support.h"
#include "view3d/robot_view.h"
#include "window/dialogs.h"
#include "window/idle_memory_return.h"
#include "window/main_window.h"
#include "window_options.h"

namespace {

// --set KEY=VALUE…: one unsaved, undoable edit of the window's scenario, made by core's --set
// parser (as trajlab-cli's). False, after the message on standard error, for a setting it refuses.
bool applySettings(trajlab::MainWindow& window, const std::vector<std::string>& overrides) {
  trajlab::Project& project = *window.project();
  std::string text = "--set";
  for (const std::string& setting : overrides) text += " " + setting;
  try {
    const std::string source =
        project.fileName().isEmpty() ? "the scenario" : project.fileName().toStdString();
    project.edit(
        trajlab::parseScenario(trajlab::scenarioToJson(project.scenario()), source, overrides),
        QString::fromStdString(text));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "trajlab: %s\n", e.what());
    return false;
  }
  return true;
}

// --recovery's answer (one of the words parseWindowOptions allows): none for "ask".
std::optional<trajlab::Dialogs::RecoveryChoice> recoveryAnswer(const std::string& word) {
  using Choice = trajlab::Dialogs::RecoveryChoice;
  if (word == "restore") return Choice::Restore;
  if (word == "discard") return Choice::Discard;
  if (word == "keep") return Choice::Later;
  return std::nullopt;
}

int runGui(int& argc, char** argv) {
  trajlab::keepFreedMemory();
  trajlab::guardFileWrites();
  // A reader that goes away (of a FIFO exported to) is an error the writer reports ("Broken
  // pipe"), never the end of the window and its unsaved work.
  ::signal(SIGPIPE, SIG_IGN);
  trajlab::useMujocoGlFormat();  // before the QApplication exists
  QApplication::setHighDpiScaleFactorRoundingPolicy(
      Qt::HighDpiScaleFactorRoundingPolicy::PassThrough);
  trajlab::LastResortApplication app(argc, argv);
  QApplication::setOrganizationName("TrajLab");
  QApplication::setApplicationName("TrajLab");
  QApplication::setApplicationVersion(trajlab::trajlabVersion());

  // The options, once Qt has taken its own (-platform, -style, …) off the arguments.
  trajlab::WindowOptions options;
  try {
    options = trajlab::parseWindowOptions({argv + 1, argv + argc});
  } catch (const trajlab::cli::UsageError& e) {
    std::fprintf(stderr, "trajlab: %s\n\n%s", e.what(), trajlab::windowUsage().c_str());
    return 2;
  }
  if (options.help) {
    std::fputs(trajlab::windowUsage().c_str(), stdout);
    return 0;
  }
  if (options.version) {
    std::printf("trajlab %s\n", qPrintable(QApplication::applicationVersion()));
    return 0;
  }
  const bool shooting = options.screenshot.has_value();
  const QString shot = QString::fromStdString(options.view);
  const auto answer = recoveryAnswer(options.recovery.value_or(shooting ? "keep" : "ask"));
  // A screenshot is a PNG image: anything else is refused before the window is made.
  const QString screenshotFile = QString::fromStdString(options.screenshot.value_or(""));
  if (shooting && QFileInfo(screenshotFile).suffix().toLower() != "png") {
    std::fprintf(stderr,
                 "trajlab: --screenshot %s: unknown image format '.%s' (a screenshot is a PNG: use "
                 ".png)\n",
                 qPrintable(screenshotFile), qPrintable(QFileInfo(screenshotFile).suffix()));
    return 2;
  }
  app.setInteractive(!shooting);

  // Screenshots use the default layout, not the user's remembered one, and simulate Table 2's
  // tracked values only when the picture shows them.
  trajlab::MainWindow window(
      trajlab::MainWindow::Options{.useSettings = !shooting,
                                   .recoveryDir = trajlab::RecoveryStore::defaultDir(),
                                   .recoveryAnswer = answer,
                                   .simulateTableAlways = !shooting});
  if (shooting) window.setDialogs(std::make_unique<trajlab::UnattendedDialogs>());
  window.show();
  // Work a crashed TrajLab left comes first; restored, it takes the place of FILE and --set.
  if (window.offerRecovery()) {
    if (options.file || !options.sets.empty())
      std::fprintf(stderr, "trajlab: the restored unsaved work is shown; FILE and --set are not\n");
  } else {
    if (options.file && !window.openFile(QString::fromStdString(*options.file)) && shooting)
      return 1;
    if (!options.sets.empty() && !applySettings(window, options.sets)) return 1;
  }

  if (shooting) {
    // Let the layout settle, place the time cursor (--time, else the file's, else mid-motion),
    // grab.
    window.planning()->waitForIdle();
    QApplication::processEvents();
    const auto plans = window.planning()->current();
    if (options.time)
      window.timeline()->setTime(*options.time);
    else if (!options.file && plans)
      window.timeline()->setTime(0.45 * plans->prepared.knots.duration());
    // At the screen's available size, in the workspace the view belongs to: compare, stream,
    // learn (explain) and simulate (3d) are workspaces; sweep raises its dock in Learn (the
    // lesson's sweep of s); tour: the guided tour's first step, in Learn.
    window.resize(window.screen()->availableGeometry().size());
    QApplication::processEvents();
    const QString workspace = shot == "explain" || shot == "tour" || shot == "sweep" ? "learn"
                              : shot == "3d"                                         ? "simulate"
                              : shot == "main"                                       ? "draw"
                                                                                     : shot;
    window.showWorkspace(workspace);
    if (shot == "sweep") window.raiseDock(shot);
    if (shot == "tour") {
      window.startTour();
      window.planning()->waitForIdle();
      QApplication::processEvents();
    }
    if (shot == "3d" && !window.showRobotView()) {
      std::fprintf(stderr, "trajlab: no 3D view: %s\n",
                   qPrintable(trajlab::openGlUnavailableReason()));
      return 1;
    }
    QTimer::singleShot(200, &app, [&] {
      const QImage image = shot == "3d" ? window.robotView()->grabImage() : window.grab().toImage();
      try {
        if (image.isNull())
          throw trajlab::Error("cannot write " + screenshotFile.toStdString() +
                               ": the window could not be drawn");
        trajlab::writePngImage(screenshotFile, image);  // atomically
        app.exit(0);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "trajlab: %s\n", e.what());
        app.exit(1);
      }
    });
    return app.exec();
  }
  if (options.time) window.timeline()->setTime(*options.time);
  // What keepFreedMemory keeps goes back to the system after 5 s without input or results.
  const trajlab::IdleMemoryReturn idleMemoryReturn(std::chrono::seconds(5));
  return app.exec();
}

}  // namespace

int main(int argc, char** argv) {
  return trajlab::runWithLastResort("trajlab", std::cerr, [&] { return runGui(argc, argv); });
}
