#pragma once
// A method's explanation (core/teach) as the simple HTML a QTextBrowser shows: headings, the
// equations in a monospace block, the misprints as a list.

#include <QString>

#include "plan/planner_settings.h"

namespace trajlab {

// The explanation of `settings.method`, headed by its label (spline-block shows its m).
QString explanationHtml(const PlannerSettings& settings);

}  // namespace trajlab
