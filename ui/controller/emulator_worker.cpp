#include "controller/emulator_worker.h"

#include <QTimer>

#include "transport/local_emulator.h"

namespace trajlab {

namespace {

constexpr int kPollIntervalMs = 300;  // how often the output is looked at [ms]

}  // namespace

EmulatorWorker::EmulatorWorker(QObject* parent) : QObject(parent), poll_(new QTimer(this)) {
  poll_->setInterval(kPollIntervalMs);
  connect(poll_, &QTimer::timeout, this, &EmulatorWorker::poll);
}

EmulatorWorker::~EmulatorWorker() = default;

void EmulatorWorker::start(const LocalProgram& kind, const std::vector<std::string>& arguments) {
  if (emulator_) stop();
  try {
    emulator_ = std::make_unique<LocalEmulator>(kind, arguments);
  } catch (const std::exception& e) {
    emit startFailed(QString::fromStdString(e.what()));
    return;
  }
  shown_ = 0;
  poll_->start();
  emit started(QString::fromStdString(emulator_->address()),
               QString::fromStdString(emulator_->program()));
}

void EmulatorWorker::stop() {
  if (!emulator_) return;
  poll_->stop();
  emulator_->stop();
  const QString text = QString::fromStdString(emulator_->output());
  emulator_.reset();
  emit stopped(text);
}

void EmulatorWorker::poll() {
  if (!emulator_) return;
  if (!emulator_->running()) return stop();
  const std::string text = emulator_->output();
  if (text.size() == shown_) return;
  shown_ = text.size();
  emit output(QString::fromStdString(text));
}

}  // namespace trajlab
