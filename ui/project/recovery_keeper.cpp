#include "project/recovery_keeper.h"

#include <QDateTime>

#include "project/project.h"

namespace trajlab {

RecoveryKeeper::RecoveryKeeper(Project* project, std::unique_ptr<RecoveryStore> store,
                               std::function<std::string()> viewJson, int delayMs)
    : project_(project), store_(std::move(store)), viewJson_(std::move(viewJson)) {
  timer_.setSingleShot(true);
  timer_.setInterval(delayMs);
  // Precise: the delay is a bound on how old unwritten work can be (a coarse timer may fire 5 %
  // late — three minutes on an hour's delay, and pendingWriteMs said so).
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &RecoveryKeeper::writeNow);
  // Edits, undo and redo change the scenario; save, open and new the file state.
  connect(project_, &Project::scenarioChanged, this, &RecoveryKeeper::projectChanged);
  connect(project_, &Project::fileStateChanged, this, &RecoveryKeeper::projectChanged);
}

void RecoveryKeeper::projectChanged() {
  if (finished_) return;
  if (project_->isDirty()) {
    // Not restarted by later changes: the first unwritten change waits at most one delay.
    if (!timer_.isActive()) timer_.start();
    return;
  }
  timer_.stop();
  removeCopy();
}

bool RecoveryKeeper::writeNow() {
  timer_.stop();
  if (finished_ || !project_->isDirty()) return true;
  RecoveryCopy copy{project_->scenario(), project_->fileName(), QDateTime::currentDateTimeUtc()};
  copy.scenario.viewJson = viewJson_();
  try {
    store_->write(copy);
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
    return false;
  }
  emit written();
  return true;
}

void RecoveryKeeper::finish() {
  timer_.stop();
  finished_ = true;
  removeCopy();
}

void RecoveryKeeper::removeCopy() {
  try {
    store_->remove();
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
  }
}

}  // namespace trajlab
