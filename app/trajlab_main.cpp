// trajlab: the GUI's thin main.
//   trajlab [FILE]                          opens FILE (default: the paper's example)
//   trajlab --screenshot OUT.png [--view main|3d|compare|sweep|explain|tour] [--time T] [FILE]
//                                           renders the window (or the 3D view alone) at time T
//                                           after loading, with that view's dock raised (tour:
//                                           the guided tour started), writes OUT.png, exits
//   trajlab --set KEY=VALUE… [FILE]          FILE with KEY set as trajlab-cli --set sets it, as one
//                                           unsaved edit (Undo takes it back)
//   trajlab --recovery ask|restore|discard|keep …
//                                           what becomes of unsaved work a TrajLab that did not
//                                           exit cleanly left (default ask; keep with --screenshot)

#include <QCommandLineParser>
#include <QFileInfo>
#include <QTimer>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/last_resort.h"
#include "common/live_temporaries.h"
#include "common/memory_policy.h"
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

namespace {

// --set KEY=VALUE…: one unsaved, undoable edit of the window's scenario, made by core's --set
// parser (as trajlab-cli's). False, after the message on standard error, for a setting it refuses.
bool applySettings(trajlab::MainWindow& window, const QStringList& settings) {
  trajlab::Project& project = *window.project();
  std::vector<std::string> overrides;
  for (const QString& s : settings) overrides.push_back(s.toStdString());
  try {
    const std::string source =
        project.fileName().isEmpty() ? "the scenario" : project.fileName().toStdString();
    project.edit(
        trajlab::parseScenario(trajlab::scenarioToJson(project.scenario()), source, overrides),
        "--set " + settings.join(" "));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "trajlab: %s\n", e.what());
    return false;
  }
  return true;
}

// --recovery's answer: none for "ask"; false in `ok` for a word it does not know.
std::optional<trajlab::Dialogs::RecoveryChoice> recoveryAnswer(const QString& word, bool& ok) {
  using Choice = trajlab::Dialogs::RecoveryChoice;
  ok = true;
  if (word == "restore") return Choice::Restore;
  if (word == "discard") return Choice::Discard;
  if (word == "keep") return Choice::Later;
  ok = word == "ask";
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
  QApplication::setApplicationVersion("0.1.0");

  QCommandLineParser parser;
  parser.setApplicationDescription("TrajLab: on-line trajectory planners for a 2-axis SCARA");
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption screenshot("screenshot", "Render the window to OUT.png and exit.",
                                      "OUT.png");
  const QCommandLineOption time("time", "Put the time cursor at SECONDS.", "SECONDS");
  const QCommandLineOption view("view",
                                "What --screenshot renders: main (the window), 3d, or the window "
                                "with compare (the ranking), sweep, explain or tour raised.",
                                "main|3d|compare|sweep|explain|tour", "main");
  const QCommandLineOption set("set",
                               "Set KEY=VALUE on the scenario as trajlab-cli --set does, as one "
                               "unsaved edit (Undo takes it back). Repeatable.",
                               "KEY=VALUE");
  const QCommandLineOption recovery(
      "recovery",
      "Unsaved work a TrajLab that did not exit cleanly left: ask (the default), restore it "
      "(instead of FILE and --set), discard it, or keep it for the next start (the default with "
      "--screenshot).",
      "ask|restore|discard|keep");
  parser.addOption(screenshot);
  parser.addOption(time);
  parser.addOption(view);
  parser.addOption(set);
  parser.addOption(recovery);
  parser.addPositionalArgument("FILE", "Scenario file to open.", "[FILE]");
  parser.process(app);
  const QStringList files = parser.positionalArguments();
  const bool shooting = parser.isSet(screenshot);
  const QString shot = parser.value(view);
  const QStringList views{"main", "3d", "compare", "sweep", "explain", "tour"};
  if (!views.contains(shot)) {
    std::fprintf(stderr, "trajlab: --view takes %s, not %s\n", qPrintable(views.join(", ")),
                 qPrintable(shot));
    return 2;
  }
  bool known = true;
  const auto answer = recoveryAnswer(
      parser.isSet(recovery) ? parser.value(recovery) : (shooting ? "keep" : "ask"), known);
  if (!known) {
    std::fprintf(stderr, "trajlab: --recovery takes ask, restore, discard or keep, not %s\n",
                 qPrintable(parser.value(recovery)));
    return 2;
  }
  // A screenshot is a PNG image: anything else is refused before the window is made.
  if (shooting && QFileInfo(parser.value(screenshot)).suffix().toLower() != "png") {
    std::fprintf(stderr,
                 "trajlab: --screenshot %s: unknown image format '.%s' (a screenshot is a PNG: use "
                 ".png)\n",
                 qPrintable(parser.value(screenshot)),
                 qPrintable(QFileInfo(parser.value(screenshot)).suffix()));
    return 2;
  }
  app.setInteractive(!shooting);

  // Screenshots use the default layout, not the user's remembered one.
  trajlab::MainWindow window(
      trajlab::MainWindow::Options{.useSettings = !shooting,
                                   .recoveryDir = trajlab::RecoveryStore::defaultDir(),
                                   .recoveryAnswer = answer});
  if (shooting) window.setDialogs(std::make_unique<trajlab::UnattendedDialogs>());
  window.show();
  // Work a crashed TrajLab left comes first; restored, it takes the place of FILE and --set.
  if (window.offerRecovery()) {
    if (!files.isEmpty() || parser.isSet(set))
      std::fprintf(stderr, "trajlab: the restored unsaved work is shown; FILE and --set are not\n");
  } else {
    if (!files.isEmpty() && !window.openFile(files.first()) && shooting) return 1;
    if (parser.isSet(set) && !applySettings(window, parser.values(set))) return 1;
  }

  if (shooting) {
    // Let the layout settle, place the time cursor (--time, else the file's, else mid-motion),
    // grab.
    window.planning()->waitForIdle();
    QApplication::processEvents();
    const auto plans = window.planning()->current();
    if (parser.isSet(time))
      window.timeline()->setTime(parser.value(time).toDouble());
    else if (files.isEmpty() && plans)
      window.timeline()->setTime(0.45 * plans->prepared.knots.duration());
    // compare: the window with the ranking chart raised beside Table 2; sweep, explain: their
    // docks; tour: the guided tour's first step.
    if (shot == "compare") window.raiseDock("ranking");
    if (shot == "sweep" || shot == "explain") window.raiseDock(shot);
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
          throw trajlab::Error("cannot write " + parser.value(screenshot).toStdString() +
                               ": the window could not be drawn");
        trajlab::writePngImage(parser.value(screenshot), image);  // atomically
        app.exit(0);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "trajlab: %s\n", e.what());
        app.exit(1);
      }
    });
    return app.exec();
  }
  if (parser.isSet(time)) window.timeline()->setTime(parser.value(time).toDouble());
  // What keepFreedMemory keeps goes back to the system after 5 s without input or results.
  const trajlab::IdleMemoryReturn idleMemoryReturn(std::chrono::seconds(5));
  return app.exec();
}

}  // namespace

int main(int argc, char** argv) {
  return trajlab::runWithLastResort("trajlab", std::cerr, [&] { return runGui(argc, argv); });
}
