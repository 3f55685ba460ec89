#pragma once
// The open project: one scenario (the file's content), its file name, and the undo history of
// every edit. The dirty flag is the undo stack's clean state.

#include <QObject>
#include <QString>
#include <QUndoStack>

#include "scenario/view_state.h"
#include "scenario/scenario.h"

namespace trajlab {

class Project : public QObject {
  Q_OBJECT
 public:
  explicit Project(QObject* parent = nullptr);  // the paper example, never saved

  const Scenario& scenario() const { return scenario_; }
  const QString& fileName() const { return fileName_; }  // "" = never saved
  QString displayName() const;                           // file's base name, or the scenario name
  bool isDirty() const { return !undo_.isClean(); }
  // The file is a built-in example (project/examples.h): Save asks where to save a copy.
  bool isReadOnly() const;
  QUndoStack* undoStack() { return &undo_; }

  // Replaces the scenario through an undoable command. Consecutive edits with the same non-empty
  // `mergeKey` become one undo step: all of one gesture (ScenarioEditCommand::gestureKey: a drag, a
  // held slider), or a control's within ScenarioEditCommand::kMergeWindowMs of each other (typing).
  // No-op edits are dropped.
  void edit(const Scenario& after, const QString& text, const QString& mergeKey = {});
  // A fresh project (New): clears the history.
  void reset(const Scenario& scenario, const QString& fileName = {});
  // Reads FILE and returns its view state; throws Error (ScenarioError lists every problem; a bad
  // view names its key) and then changes nothing.
  ViewState load(const QString& file);
  // Writes the scenario with `viewJson` as its view state to FILE (atomic); throws Error and then
  // changes nothing (also when FILE is in the built-in examples' folder: they are read-only). On
  // success FILE becomes the project's file and the project is clean.
  void save(const QString& file, const std::string& viewJson);
  // Unsaved work brought back (a recovery copy) for FILE ("" = never saved): when FILE can be
  // read, the file as saved starts the undo history (clean) and `work` is one edit after it, so
  // Undo returns to the file; otherwise `work` starts the history. Dirty either way, unless `work`
  // is what FILE holds. The view state is not part of the edit: the file's stays.
  void recover(const Scenario& work, const QString& file);

 signals:
  void scenarioChanged();
  void fileStateChanged();  // file name or dirty flag

 private:
  friend class ScenarioEditCommand;
  void apply(const Scenario& scenario);

  Scenario scenario_;
  QString fileName_;
  QUndoStack undo_;
};

}  // namespace trajlab
