#include "project/commands.h"

#include "project/project.h"

namespace trajlab {

ScenarioEditCommand::ScenarioEditCommand(Project* project, const QString& text, Scenario before,
                                         Scenario after, QString mergeKey)
    : QUndoCommand(text),
      project_(project),
      before_(std::move(before)),
      after_(std::move(after)),
      mergeKey_(std::move(mergeKey)) {
  lastEdit_.start();
}

void ScenarioEditCommand::undo() {
  project_->apply(before_);
}
void ScenarioEditCommand::redo() {
  project_->apply(after_);
}

// All mergeable edits share one id; mergeWith tells them apart by key and, for a control's
// edits, by time.
int ScenarioEditCommand::id() const {
  return mergeKey_.isEmpty() ? -1 : 1;
}

bool ScenarioEditCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = static_cast<const ScenarioEditCommand*>(other);
  if (next->mergeKey_ != mergeKey_) return false;
  if (!mergeKey_.startsWith(kGesturePrefix) && lastEdit_.elapsed() > kMergeWindowMs) return false;
  after_ = next->after_;
  setText(next->text());
  lastEdit_.restart();
  setObsolete(after_ == before_);
  return true;
}

}  // namespace trajlab
