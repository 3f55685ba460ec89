#pragma once
// The markup of the teaching texts (method_explanation): prose with formulas in a small TeX-like
// language, parsed into a tree that the window typesets (ui/explain/math_html.h) and the CLI
// prints as plain Unicode (plainText below). Markup the parser does not know is an Error naming
// the place and the rule: nothing is dropped or shown raw.
//
// Prose: text as written, with inline formulas between $…$ and setting keys between `…`
// ("tb = r·tf with `planner.blend_ratio`"). `_ ^ \ { }` outside both are errors.
// Formulas (inside $…$, and every equation):
//   x_k   x_{k−1}   subscript of one character or of a {group}
//   x^2   x^{n+1}   superscript, alike
//   \frac{a}{b}     a stacked fraction (equations only; inline, write a/b)
//   \cases{a & if a \\ b & if b}  a left brace before rows of value & condition (equations only)
//   \text{words}    upright words
//   \quad           a wide space
//   -               the minus sign − (as U+2212 is)
// Latin letters and lower-case Greek are variables (italic when typeset); digits, capital Greek
// (Θ, Δ), operators and punctuation are upright. Spaces are kept as written.
// An equation: lines separated by '\n', each split at '&' into cells aligned in columns, as in
// TeX's align ("C_0 &= Θ_{m−1}"); the spaces at a cell's ends are dropped (so are those of a
// \cases cell).

#include <string>
#include <string_view>
#include <vector>

namespace trajlab {

struct MathNode;
using MathRow = std::vector<MathNode>;               // a run of text and formula pieces
using MathGrid = std::vector<std::vector<MathRow>>;  // rows of cells

struct MathNode {
  enum class Kind {
    Text,         // prose, as written
    Code,         // a setting key between `…`, as written
    Formula,      // an inline formula: parts[0]
    Symbols,      // formula characters: variables, digits, operators, spaces ('-' made '−')
    Words,        // \text{…}
    Quad,         // \quad
    Subscript,    // parts[0]: the script
    Superscript,  // parts[0]: the script
    Fraction,     // parts[0] over parts[1]
    Cases,        // grid: rows of {value} or {value, condition}
  };
  Kind kind = Kind::Text;
  std::string text;            // Text, Code, Symbols, Words
  std::vector<MathRow> parts;  // Formula, Subscript, Superscript, Fraction
  MathGrid grid;               // Cases
};

// Prose with inline formulas. Error "markup: … at character N of "TEXT"" on bad markup.
MathRow parseProse(std::string_view text);

// An equation (display): its lines of aligned cells.
MathGrid parseEquation(std::string_view text);

// Plain Unicode, one line: sub- and superscripts as Unicode's sub/superscript characters where it
// has them all (θᵢ₋₁, u²), else kept as markup (t_b, m_left; braces only around more than
// letters and digits).
std::string plainText(const MathRow& prose);

// Plain Unicode lines ('\n' between them): cells padded into columns, a fraction as a/b (an
// operand of more than one symbol in parentheses), cases one row a line after a brace (⎧ ⎨ ⎩).
std::string plainText(const MathGrid& equation);

}  // namespace trajlab
