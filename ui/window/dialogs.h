#pragma once
// Every modal question the main window asks, behind one interface so that tests can answer them
// (and record error messages) without a person at the screen.

#include <QString>

class QDateTime;
class QWidget;

namespace trajlab {

class Dialogs {
 public:
  enum class SaveChoice { Save, Discard, Cancel };
  enum class TourLeaveChoice { Restore, Keep, Cancel };
  enum class RecoveryChoice { Restore, Discard, Later };

  virtual ~Dialogs() = default;
  virtual void error(QWidget* parent, const QString& title, const QString& text);
  // "Save changes to NAME?" before the project is replaced or the window closes.
  virtual SaveChoice askSaveChanges(QWidget* parent, const QString& name);
  // "Return to your scenario?" when the guided tour ends: Restore the one from before the tour,
  // Keep the tour's, or Cancel (stay in the tour).
  virtual TourLeaveChoice askLeaveTour(QWidget* parent);
  // "Restore unsaved work?" at start, for a copy a TrajLab that did not exit cleanly left of WHAT
  // (the file's name, or "the untitled scenario NAME") at `savedAt`: Restore it into this window,
  // Discard (delete) it, or keep it for Later (the next start).
  virtual RecoveryChoice askRestore(QWidget* parent, const QString& what, const QDateTime& savedAt);
  // File choosers; an empty string means cancelled.
  virtual QString openFileName(QWidget* parent, const QString& title, const QString& dir,
                               const QString& filter);
  virtual QString saveFileName(QWidget* parent, const QString& title, const QString& suggestion,
                               const QString& filter);
};

// For runs without a person at the screen (trajlab --screenshot): errors go to standard error,
// nothing is asked (changes are discarded, no file is chosen, the tour restores, recovery copies
// are kept for later).
class UnattendedDialogs : public Dialogs {
 public:
  void error(QWidget* parent, const QString& title, const QString& text) override;
  SaveChoice askSaveChanges(QWidget*, const QString&) override { return SaveChoice::Discard; }
  TourLeaveChoice askLeaveTour(QWidget*) override { return TourLeaveChoice::Restore; }
  RecoveryChoice askRestore(QWidget*, const QString&, const QDateTime&) override {
    return RecoveryChoice::Later;
  }
  QString openFileName(QWidget*, const QString&, const QString&, const QString&) override {
    return {};
  }
  QString saveFileName(QWidget*, const QString&, const QString&, const QString&) override {
    return {};
  }
};

}  // namespace trajlab
