#include "project/claimed_copy.h"

#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QLockFile>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "common/error.h"

namespace trajlab {

std::unique_ptr<ClaimedCopy> ClaimedCopy::claim(const QString& file) {
  auto lock = std::make_unique<QLockFile>(file + ".lock");
  // Stale only when its process is gone: a running instance's lock never ages out.
  lock->setStaleLockTime(0);
  if (!lock->tryLock(0)) return nullptr;
  return std::unique_ptr<ClaimedCopy>(new ClaimedCopy(file, std::move(lock)));
}

ClaimedCopy::ClaimedCopy(QString file, std::unique_ptr<QLockFile> lock)
    : file_(std::move(file)), lock_(std::move(lock)) {}

ClaimedCopy::~ClaimedCopy() = default;

RecoveryCopy ClaimedCopy::read() const {
  return readRecoveryCopy(file_);
}

void ClaimedCopy::discard() {
  removeRecoveryCopy(file_);
}

QString ClaimedCopy::keepAside() {
  const QString base =
      file_ + ".unreadable-" + QDateTime::currentDateTime().toString("yyyyMMdd-hhmmss");
  QString aside = base;
  for (int n = 2; QFileInfo::exists(aside); ++n) aside = base + "-" + QString::number(n);
  // rename(2) moves folders too (a "copy" may be one).
  if (std::rename(QFile::encodeName(file_).constData(), QFile::encodeName(aside).constData()) != 0)
    throw Error("cannot move " + file_.toStdString() + " aside to " + aside.toStdString() + ": " +
                std::strerror(errno));
  return aside;
}

}  // namespace trajlab
