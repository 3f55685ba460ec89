#pragma once
// A drawing file (G-code, a CSV of taught points: the formats of import/import_format.h) as the
// window imports it: the current scenario with its path replaced by the file's first sub-path.

#include <QString>

#include "scenario/scenario.h"

namespace trajlab {

// Whether FILE's extension is an import format's (a drop of it imports rather than opens).
bool isDrawingFile(const QString& file);

// The current scenario `base` following FILE's first sub-path (its robot, knots, planner and
// servo kept; timing from the file when it gives one). Throws Error naming the file, the line and
// the rule, or every problem of the result. `note`, when the file holds several sub-paths, says
// which was taken and how to choose another.
Scenario importedScenario(const QString& file, const Scenario& base, QString* note);

// A file dialog's filter of the import formats.
QString drawingFileFilter();

}  // namespace trajlab
