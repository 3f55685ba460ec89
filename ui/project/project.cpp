#include "project/project.h"

#include <QFileInfo>

#include "common/error.h"
#include "project/commands.h"
#include "project/examples.h"
#include "scenario/scenario_file.h"

namespace trajlab {

Project::Project(QObject* parent) : QObject(parent), scenario_(paperExample()) {
  connect(&undo_, &QUndoStack::cleanChanged, this, &Project::fileStateChanged);
}

QString Project::displayName() const {
  if (!fileName_.isEmpty()) return QFileInfo(fileName_).fileName();
  return QString::fromStdString(scenario_.name);
}

bool Project::isReadOnly() const {
  return !fileName_.isEmpty() && isInExamples(fileName_);
}

void Project::edit(const Scenario& after, const QString& text, const QString& mergeKey) {
  if (after == scenario_) return;
  undo_.push(new ScenarioEditCommand(this, text, scenario_, after, mergeKey));
}

void Project::reset(const Scenario& scenario, const QString& fileName) {
  undo_.clear();
  fileName_ = fileName;
  apply(scenario);
  emit fileStateChanged();
}

ViewState Project::load(const QString& file) {
  // The file's checks (loadScenario) include its view's.
  const Scenario loaded = loadScenario(file.toStdString());
  reset(loaded, QFileInfo(file).absoluteFilePath());
  return viewStateFromJson(loaded.viewJson);
}

void Project::save(const QString& file, const std::string& viewJson) {
  if (isInExamples(file))
    throw Error(file.toStdString() +
                ": the built-in examples are read-only: save your copy in another folder");
  Scenario toWrite = scenario_;
  toWrite.viewJson = viewJson;
  saveScenario(file.toStdString(), toWrite);
  scenario_.viewJson = viewJson;  // view state is not an edit: no undo step, no dirty flag
  fileName_ = QFileInfo(file).absoluteFilePath();
  undo_.setClean();
  emit fileStateChanged();
}

void Project::recover(const Scenario& work, const QString& file) {
  if (!file.isEmpty()) {
    try {
      load(file);
      Scenario edited = work;
      edited.viewJson = scenario_.viewJson;
      edit(edited, tr("Recovered unsaved work"));
      return;
    } catch (const Error&) {
      // The file is gone or unreadable: the work alone, still belonging to it.
    }
  }
  reset(work, file);
  undo_.resetClean();
}

void Project::apply(const Scenario& scenario) {
  scenario_ = scenario;
  emit scenarioChanged();
}

}  // namespace trajlab
