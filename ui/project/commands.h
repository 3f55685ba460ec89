#pragma once
// The one undoable edit: the scenario before and after. Scenarios are small values, so a full copy
// keeps every edit (drawing, dragging, any parameter) exact to undo without per-field command
// types.

#include <QElapsedTimer>
#include <QUndoCommand>

#include "scenario/scenario.h"

namespace trajlab {

class Project;

class ScenarioEditCommand : public QUndoCommand {
 public:
  ScenarioEditCommand(Project* project, const QString& text, Scenario before, Scenario after,
                      QString mergeKey);
  void undo() override;
  void redo() override;
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

  static constexpr int kMergeWindowMs = 1500;  // edits of one control closer than this merge

 private:
  Project* project_;
  Scenario before_, after_;
  QString mergeKey_;
  QElapsedTimer lastEdit_;
};

}  // namespace trajlab
