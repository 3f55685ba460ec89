#pragma once
// A method's texts from the core's table, as QStrings for the widgets.

#include <QString>

#include "plan/method_id.h"

namespace trajlab {

QString methodName(Method method);     // the paper's notation, "LSPB + 3-3…3"
QString methodId(Method method);       // "lspb+cubic"
QString methodSummary(Method method);  // one line for tooltips

}  // namespace trajlab
