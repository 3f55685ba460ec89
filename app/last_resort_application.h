#pragma once
// The GUI's QApplication with a last resort on Qt's notify path: an exception that an event
// handler lets through (Qt cannot carry one across its event loop) is reported once, as
// "trajlab: stopped by …" (common/last_resort.h) on standard error and, for a person at the
// screen, in a message box; then the event loop ends with exit status 1.

#include <QApplication>

namespace trajlab {

class LastResortApplication : public QApplication {
 public:
  // As QApplication: `argc` must outlive the application.
  LastResortApplication(int& argc, char** argv);

  // Whether the report is shown in a message box too (default true; false for unattended runs
  // such as --screenshot, where nobody would close it).
  void setInteractive(bool interactive) { interactive_ = interactive; }

  // QApplication::notify, with the last resort.
  bool notify(QObject* receiver, QEvent* event) override;

 private:
  bool interactive_ = true;
  bool failed_ = false;  // reported already: the loop is ending
};

}  // namespace trajlab
