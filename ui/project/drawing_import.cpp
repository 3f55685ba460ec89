#include "project/drawing_import.h"

#include <QFileInfo>
#include <QObject>

#include "import/import_format.h"
#include "import/scenario_from_drawing.h"

namespace trajlab {

bool isDrawingFile(const QString& file) {
  return importFormatOf(file.toStdString()) != nullptr;
}

Scenario importedScenario(const QString& file, const Scenario& base, QString* note) {
  const std::string path = file.toStdString();
  const Drawing drawing = requireImportFormatOf(path).read(path, {});
  DrawingImport request;
  request.source = QFileInfo(file).fileName().toStdString();
  Scenario scenario = scenarioFromDrawing(drawing, request, base);
  if (note)
    *note = drawing.paths.size() > 1
                ? QObject::tr(
                      "%1 holds %2 sub-paths: imported the first (trajlab-cli import "
                      "--path K takes another)")
                      .arg(QFileInfo(file).fileName())
                      .arg(drawing.paths.size())
                : QString();
  return scenario;
}

QString drawingFileFilter() {
  return QString::fromStdString(importDialogFilter());
}

}  // namespace trajlab
