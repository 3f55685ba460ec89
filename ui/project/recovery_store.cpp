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
