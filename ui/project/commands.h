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

  // A control's edits (typing, wheel, keys on one field: the key names the control) merge when
  // closer than this [ms].
  static constexpr int kMergeWindowMs = 1500;
  // The merge key of one press–release gesture (a drag on the canvas, a slider held): `gesture`
  // names the gesture and must differ between gestures. Its edits merge however long it lasts (a
  // busy machine can take seconds between two mouse moves); a new gesture starts a new step.
  static QString gestureKey(const QString& gesture) { return kGesturePrefix + gesture; }

 private:
  static constexpr const char* kGesturePrefix = "gesture:";
  Project* project_;
  Scenario before_, after_;
  QString mergeKey_;
  QElapsedTimer lastEdit_;
};

}  // namespace trajlab
