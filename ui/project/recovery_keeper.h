#pragma once
// Keeps this instance's recovery copy in step with the project: while the project is dirty, the
// copy is written kDelayMs after the first change since the last write (every change in between
// goes into that one write, so a drag or a slider sweep costs one write every kDelayMs, and no
// edit is older than that on disk); when the project becomes clean (saved, opened, new, undone to
// its saved state) the copy is deleted. Writes happen in the GUI thread (a scenario of 10⁵ points
// is a few MB).

#include <QObject>
#include <QTimer>
#include <functional>
#include <memory>
#include <string>

#include "project/recovery_store.h"

namespace trajlab {

class Project;

class RecoveryKeeper : public QObject {
  Q_OBJECT
 public:
  static constexpr int kDelayMs = 2000;  // from a change to its copy on disk [ms]

  // Keeps `store`'s copy for `project` (which must outlive the keeper); `viewJson` gives the
  // window's view state as the project file's "view" holds it, asked at every write.
  RecoveryKeeper(Project* project, std::unique_ptr<RecoveryStore> store,
                 std::function<std::string()> viewJson, int delayMs = kDelayMs);

  // The folder and this instance's copy.
  RecoveryStore& store() { return *store_; }
  // Writes the copy at once when the project is dirty (restored work: before the copy it came
  // from is deleted). False, after `failed`, when it could not be written.
  bool writeNow();
  // A clean exit: stops keeping the copy and deletes it.
  void finish();
  // How long until the copy is written [ms]; -1 when no write is due.
  int pendingWriteMs() const { return timer_.isActive() ? timer_.remainingTime() : -1; }

 signals:
  // The copy was written (after a change, or by writeNow).
  void written();
  // The copy could not be written or deleted: the error, naming the file and why.
  void failed(const QString& message);

 private:
  void projectChanged();
  void removeCopy();  // the copy deleted, or `failed`

  Project* project_;
  std::unique_ptr<RecoveryStore> store_;
  std::function<std::string()> viewJson_;
  QTimer timer_;
  bool finished_ = false;
};

}  // namespace trajlab
