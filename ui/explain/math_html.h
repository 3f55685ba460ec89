#pragma once
// The teaching markup (core/teach/math_markup.h) typeset in the rich-text subset a QTextDocument
// shows: variables in italic serif, <sub>/<sup> scripts, a fraction as a two-row table whose
// numerator cell has a rule under it, \cases as a brace of stacked pieces (⎧ ⎪ ⎨ ⎩) beside a table
// of rows, an equation's aligned lines as a table. Tables are blocks in a QTextDocument, so a
// line that holds a fraction becomes a one-row table of its pieces, each centred on the line.
// No font size is set anywhere: everything follows the document's (the application's) font.
// Plain strings in and out (no Qt), so the exact HTML is what the tests check.

#include <string>

#include "teach/math_markup.h"

namespace trajlab {

// Prose with inline formulas, as HTML inside a paragraph (escaped; keys as <code>).
std::string proseHtml(const MathRow& prose);

// An equation as one HTML table (a block) as wide as the formula, shaded with `background`
// ("#f1f3f6"; empty: none). Put it at the page's left edge, not in a table's cell or an indented
// block (see the .cpp).
std::string equationHtml(const MathGrid& equation, const std::string& background = "");

}  // namespace trajlab
