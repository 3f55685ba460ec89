#pragma once
// The folder of recovery copies and this instance's own copy in it. Every running TrajLab window
// owns one copy, copy-PID-TIME-RANDOM.json, and holds its lock (the same name + ".lock", a
// QLockFile) for as long as it runs, so no other instance ever offers a running instance's copy; a
// copy whose lock is gone or stale (its process killed) is an orphan, offered at the next start.
// Copies are written atomically (core's AtomicFileWriter: a hidden temporary beside the copy,
// renamed over it), so a reader sees the old copy or the new one, never a part.

#include <QString>
#include <memory>
#include <vector>

#include "project/claimed_copy.h"
#include "project/recovery_copy.h"

class QLockFile;

namespace trajlab {

class RecoveryStore {
 public:
  // Keeps copies in DIR (made when missing) and takes this instance's lock there; removes the
  // locks of instances that ended without a copy (killed before they had unsaved work). Throws
  // Error "cannot keep recovery copies in DIR: reason".
  explicit RecoveryStore(const QString& dir);
  ~RecoveryStore();  // releases the lock; the copy stays unless remove() was called (clean exit)
  RecoveryStore(const RecoveryStore&) = delete;
  RecoveryStore& operator=(const RecoveryStore&) = delete;

  // $TRAJLAB_RECOVERY_DIR when set, else the user's application data folder + "/recovery"
  // (QStandardPaths::AppDataLocation; ~/.local/share/TrajLab/TrajLab/recovery on Linux).
  static QString defaultDir();

  // The folder.
  const QString& dir() const { return dir_; }
  // This instance's copy (written or not).
  const QString& copyFile() const { return copyFile_; }
  // Whether this instance's copy is on disk.
  bool hasCopy() const;
  // Writes this instance's copy atomically. Throws Error "cannot write FILE: reason".
  void write(const RecoveryCopy& copy);
  // Deletes this instance's copy, when there is one. Throws Error "cannot remove FILE: reason".
  void remove();
  // The copies in the folder whose instance no longer runs, newest first (by the files' times),
  // each claimed for this instance while the returned object lives; copies of running instances
  // and copies another starting instance has claimed are left alone. Anything named *.json counts,
  // folders too, so that a copy that cannot be read is reported, not passed over.
  std::vector<std::unique_ptr<ClaimedCopy>> claimOrphans() const;

 private:
  QString dir_, copyFile_;
  std::unique_ptr<QLockFile> lock_;
};

}  // namespace trajlab
