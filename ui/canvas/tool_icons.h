#pragma once
// Icons of the drawing tools, painted in code (crisp at any device pixel ratio).

#include <QIcon>

namespace trajlab {

enum class ToolIcon { Select, Line, Polyline, Arc, Freehand, Snap, Fit };
QIcon toolIcon(ToolIcon which);

}  // namespace trajlab
