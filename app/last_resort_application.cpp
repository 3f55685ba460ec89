#include "last_resort_application.h"

#include <QMessageBox>
#include <cstdio>
#include <exception>

#include "common/last_resort.h"

namespace trajlab {

LastResortApplication::LastResortApplication(int& argc, char** argv) : QApplication(argc, argv) {}

bool LastResortApplication::notify(QObject* receiver, QEvent* event) {
  try {
    return QApplication::notify(receiver, event);
  } catch (...) {
    if (failed_) return false;
    failed_ = true;
    const std::string reason = unexpectedFailure(std::current_exception());
    std::fprintf(stderr, "trajlab: stopped by %s\n", reason.c_str());
    if (interactive_)
      QMessageBox::critical(nullptr, "TrajLab",
                            QString::fromStdString("TrajLab stopped by " + reason + "."));
    QCoreApplication::exit(1);
    return false;
  }
}

}  // namespace trajlab
