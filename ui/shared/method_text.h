#pragma once
// A method's texts from the core's table, as QStrings for the widgets.

#include <QString>

#include "plan/method_id.h"

namespace trajlab {

QString methodName(Method method);     // the paper's notation, "LSPB + 3-3…3"
QString methodId(Method method);       // "lspb+cubic"
QString methodSummary(Method method);  // one line for tooltips
// A core message with every method it names (the core's form "method 'ID'", as the files and the
// command line know it) named as the window shows it: "method 'block-434' needs at least 3 knot
// segments" → "4-3-4… needs at least 3 knot segments". Anything else (an id the core does not
// know, the "(known: …)" list of a file's bad method) is left as it is.
QString withMethodNames(const QString& message);

}  // namespace trajlab
