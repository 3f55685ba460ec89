#pragma once
// A recovery copy another TrajLab left behind when it ended without a clean exit, locked for this
// instance while it decides what to do with it, so that no other instance offers it meanwhile.

#include <QString>
#include <memory>

#include "project/recovery_copy.h"

class QLockFile;

namespace trajlab {

class ClaimedCopy {
 public:
  // Claims the copy FILE through its lock FILE.lock: taken when no lock is there or the lock's
  // process no longer runs (a stale lock of a killed TrajLab is taken over). Null when a running
  // instance holds it.
  static std::unique_ptr<ClaimedCopy> claim(const QString& file);
  ~ClaimedCopy();  // releases the lock; the copy stays where it is (Later)
  ClaimedCopy(const ClaimedCopy&) = delete;
  ClaimedCopy& operator=(const ClaimedCopy&) = delete;

  // The copy's file name.
  const QString& file() const { return file_; }
  // Reads it; throws Error as readRecoveryCopy does.
  RecoveryCopy read() const;
  // Deletes the copy (Discard, or its work restored into this instance's own copy). Throws Error
  // "cannot remove FILE: reason".
  void discard();
  // Renames an unreadable copy to FILE.unreadable-yyyyMMdd-hhmmss (or with -2, -3 … when that is
  // taken), where no instance offers it again but a person can still look at it; returns the new
  // name. Throws Error "cannot move FILE aside to NEW: reason".
  QString keepAside();

 private:
  ClaimedCopy(QString file, std::unique_ptr<QLockFile> lock);

  QString file_;
  std::unique_ptr<QLockFile> lock_;
};

}  // namespace trajlab
