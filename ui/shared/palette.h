#pragma once
// Colours shared by the canvas, the plots and the comparison table, so that a method or a joint
// has the same colour everywhere.

#include <QColor>

#include "plan/method_id.h"

namespace trajlab {

QColor methodColor(Method method);
QColor jointColor(int joint);  // θ1, θ2

}  // namespace trajlab
