#include "qt_messages.h"

#include <QString>
#include <QtGlobal>
#include <mutex>

namespace trajlab {

namespace {

std::mutex& lock() {
  static std::mutex mutex;
  return mutex;
}

std::vector<std::string>& recorded() {
  static std::vector<std::string> messages;
  return messages;
}

void record(QtMsgType, const QMessageLogContext&, const QString& message) {
  const std::lock_guard<std::mutex> guard(lock());
  recorded().push_back(message.toStdString());
}

}  // namespace

void recordQtMessages() {
  qInstallMessageHandler(record);
}

std::vector<std::string> takeQtMessages() {
  const std::lock_guard<std::mutex> guard(lock());
  std::vector<std::string> messages;
  messages.swap(recorded());
  return messages;
}

}  // namespace trajlab
