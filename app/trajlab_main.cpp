// trajlab: the GUI's thin main.
//   trajlab [FILE]                          opens FILE (default: the paper's example)
//   trajlab --screenshot OUT.png [--view main|3d|compare|sweep|explain|tour] [--time T] [FILE]
//                                           renders the window (or the 3D view alone) at time T
//                                           after loading, with that view's dock raised (tour:
//                                           the guided tour started), writes OUT.png, exits

#include <QCommandLineParser>
#include <QTimer>
#include <cstdio>
#include <iostream>
#include <memory>

#include "common/last_resort.h"
#include "common/live_temporaries.h"
#include "common/memory_policy.h"
#include "last_resort_application.h"
#include "project/planning.h"
#include "timeline/timeline.h"
#include "view3d/gl_support.h"
#include "view3d/robot_view.h"
#include "window/dialogs.h"
#include "window/main_window.h"

namespace {

int runGui(int& argc, char** argv) {
  trajlab::keepFreedMemory();
  trajlab::removeTemporariesOnSignal();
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
  parser.addOption(screenshot);
  parser.addOption(time);
  parser.addOption(view);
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
  app.setInteractive(!shooting);

  // Screenshots use the default layout, not the user's remembered one.
  trajlab::MainWindow window(trajlab::MainWindow::Options{.useSettings = !shooting});
  if (shooting) window.setDialogs(std::make_unique<trajlab::UnattendedDialogs>());
  window.show();
  if (!files.isEmpty() && !window.openFile(files.first()) && shooting) return 1;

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
      const bool ok = !image.isNull() && image.save(parser.value(screenshot));
      if (!ok)
        std::fprintf(stderr, "trajlab: cannot write %s\n", qPrintable(parser.value(screenshot)));
      app.exit(ok ? 0 : 1);
    });
    return app.exec();
  }
  if (parser.isSet(time)) window.timeline()->setTime(parser.value(time).toDouble());
  return app.exec();
}

}  // namespace

int main(int argc, char** argv) {
  return trajlab::runWithLastResort("trajlab", std::cerr, [&] { return runGui(argc, argv); });
}
