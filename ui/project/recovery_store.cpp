#include "project/recovery_store.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QLockFile>
#include <QRandomGenerator>
#include <QStandardPaths>

#include "common/error.h"
#include "common/file_io.h"

namespace trajlab {

namespace {

// The locks in `dir` whose copy is gone and whose process no longer runs (a window killed before
// it had unsaved work leaves its lock and nothing else), removed at once: QLockFile recognises a
// lock as stale when its process has ended, and unlocking the lock taken over deletes it. The
// locks of running instances (`own` included) are left alone.
void removeAbandonedLocks(const QString& dir, const QString& own) {
  const QString suffix = ".lock";
  for (const QFileInfo& entry : QDir(dir).entryInfoList({"*.json" + suffix}, QDir::Files)) {
    const QString lockFile = entry.absoluteFilePath();
    if (lockFile == own || QFileInfo::exists(lockFile.chopped(suffix.size()))) continue;
    QLockFile lock(lockFile);
    lock.setStaleLockTime(0);  // stale only when its process is gone
    if (lock.tryLock(0)) lock.unlock();
  }
}

}  // namespace

RecoveryStore::RecoveryStore(const QString& dir) : dir_(QDir(dir).absolutePath()) {
  const auto fail = [&](const QString& why) {
    return Error("cannot keep recovery copies in " + dir_.toStdString() + ": " + why.toStdString());
  };
  if (!QDir().mkpath(dir_)) throw fail("the folder cannot be made");
  // A name no other instance has: the process, the time and a random number.
  const QString name = QString("copy-%1-%2-%3.json")
                           .arg(QCoreApplication::applicationPid())
                           .arg(QDateTime::currentMSecsSinceEpoch())
                           .arg(QRandomGenerator::global()->bounded(1u << 16), 4, 16, QChar('0'));
  copyFile_ = QDir(dir_).filePath(name);
  lock_ = std::make_unique<QLockFile>(copyFile_ + ".lock");
  lock_->setStaleLockTime(0);
  if (!lock_->tryLock(0))
    throw fail(lock_->error() == QLockFile::PermissionError ? "the folder is not writable"
                                                            : "its lock cannot be taken");
  removeAbandonedLocks(dir_, copyFile_ + ".lock");
}

RecoveryStore::~RecoveryStore() = default;

QString RecoveryStore::defaultDir() {
  const QByteArray dir = qgetenv("TRAJLAB_RECOVERY_DIR");
  if (!dir.isEmpty()) return QString::fromLocal8Bit(dir);
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
      .filePath("recovery");
}

bool RecoveryStore::hasCopy() const {
  return QFileInfo::exists(copyFile_);
}

void RecoveryStore::write(const RecoveryCopy& copy) {
  writeFileAtomically(copyFile_.toStdString(), recoveryCopyToJson(copy));
}

void RecoveryStore::remove() {
  removeRecoveryCopy(copyFile_);
}

std::vector<std::unique_ptr<ClaimedCopy>> RecoveryStore::claimOrphans() const {
  std::vector<std::unique_ptr<ClaimedCopy>> orphans;
  // Hidden files (the atomic writer's temporaries) are not listed.
  const QFileInfoList entries = QDir(dir_).entryInfoList(
      {"*.json"}, QDir::Files | QDir::Dirs | QDir::System | QDir::NoDotAndDotDot, QDir::Time);
  for (const QFileInfo& entry : entries) {
    if (entry.absoluteFilePath() == copyFile_) continue;
    if (auto claimed = ClaimedCopy::claim(entry.absoluteFilePath()))
      orphans.push_back(std::move(claimed));
  }
  return orphans;
}

}  // namespace trajlab
