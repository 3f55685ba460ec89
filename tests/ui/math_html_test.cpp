// ui/explain's typesetting of the teaching markup: the exact rich text for a subscript, sub- and
// superscripts together and nested, a fraction, cases with an aligned line, a misprint note.

#include "explain/math_html.h"

#include <gtest/gtest.h>

namespace trajlab {
namespace {

// The serif span of an inline formula, the opening of a table of formula pieces; no cell of a
// formula wraps.
const std::string kSpan = "<span style=\"font-family: 'DejaVu Serif', serif;\">";
const std::string kTable =
    "<table cellspacing=\"0\" cellpadding=\"0\" style=\"font-family: 'DejaVu Serif', serif;\">";

TEST(MathHtml, Subscript) {
  EXPECT_EQ(proseHtml(parseProse("at $v_{n−1}$")),
            "at " + kSpan + "<i>v</i><sub><i>n</i>−1</sub></span>");
}

TEST(MathHtml, SubAndSuperscriptsTogetherAndNested) {
  EXPECT_EQ(proseHtml(parseProse("$T_b^2$ and $x_{a_k}$")),
            kSpan + "<i>T</i><sub><i>b</i></sub><sup>2</sup></span> and " + kSpan +
                "<i>x</i><sub><i>a</i><sub><i>k</i></sub></sub></span>");
}

TEST(MathHtml, Fraction) {
  // Shaded; the line holds a fraction, so it is a one-row table: "m_i = " (its last space kept),
  // then the numerator over a rule over the denominator, each with a thin space at both sides.
  EXPECT_EQ(
      equationHtml(parseEquation("m_i = \\frac{Δ_i}{T_{i−1}}"), "#f1f3f6"),
      "<table width=\"1\" cellspacing=\"0\" cellpadding=\"3\" bgcolor=\"#f1f3f6\" "
      "style=\"font-family: 'DejaVu Serif', "
      "serif;\"><tr><td valign=\"middle\" align=\"left\" style=\"white-space: nowrap;\">" +
          kTable +
          "<tr><td valign=\"middle\" style=\"white-space: nowrap;\"><i>m</i><sub><i>i</i></sub> "
          "=&nbsp;</td>"
          "<td valign=\"middle\" style=\"white-space: nowrap;\"><table cellspacing=\"0\" "
          "cellpadding=\"0\" "
          "style=\"font-family: 'DejaVu Serif', serif; border-collapse: collapse;\">"
          "<tr><td align=\"center\" style=\"white-space: nowrap; border-bottom: 1px "
          "solid;\">&#8201;"
          "Δ<sub><i>i</i></sub>&#8201;</td></tr>"
          "<tr><td align=\"center\" style=\"white-space: "
          "nowrap;\">&#8201;<i>T</i><sub><i>i</i>−1</sub>&#8201;</td></tr>"
          "</table></td></tr></table></td></tr></table>");
}

TEST(MathHtml, CasesAndAnAlignedLine) {
  // Two columns (right, left) as TeX's align; the brace three pieces tall beside the rows of
  // value and condition (a quad before the condition).
  EXPECT_EQ(
      equationHtml(parseEquation("f &= \\cases{a & τ ≤ 1 \\\\ b & τ > 1}\nC_0 &= 1")),
      "<table width=\"1\" cellspacing=\"0\" cellpadding=\"3\" style=\"font-family: 'DejaVu Serif', "
      "serif;\"><tr><td valign=\"middle\" align=\"right\" style=\"white-space: "
      "nowrap;\"><i>f</i></td>"
      "<td valign=\"middle\" align=\"left\" style=\"white-space: nowrap;\">" +
          kTable +
          "<tr><td valign=\"middle\" style=\"white-space: nowrap;\">=&nbsp;</td>"
          "<td valign=\"middle\" width=\"1\" style=\"white-space: nowrap;\">⎧<br/>⎨<br/>⎩</td><td "
          "valign=\"middle\" style=\"white-space: nowrap;\">" +
          kTable +
          "<tr><td valign=\"middle\" style=\"white-space: nowrap;\"><i>a</i></td>"
          "<td valign=\"middle\" style=\"white-space: nowrap;\">&nbsp;&nbsp;&nbsp;&nbsp;<i>τ</i> ≤ "
          "1</td></tr>"
          "<tr><td valign=\"middle\" style=\"white-space: nowrap;\"><i>b</i></td>"
          "<td valign=\"middle\" style=\"white-space: nowrap;\">&nbsp;&nbsp;&nbsp;&nbsp;<i>τ</i> "
          "&gt; 1</td></tr>"
          "</table></td></tr></table></td></tr>"
          "<tr><td valign=\"middle\" align=\"right\" style=\"white-space: "
          "nowrap;\"><i>C</i><sub>0</sub></td>"
          "<td valign=\"middle\" align=\"left\" style=\"white-space: nowrap;\">= "
          "1</td></tr></table>");
}

TEST(MathHtml, MisprintNote) {
  // Prose escaped, formulas in serif with the variables italic, a setting key as code.
  EXPECT_EQ(proseHtml(parseProse("Eqs. 8, 9 and 13 print “$T − v$” for the product $T·v$; "
                                 "see `planner.blend_ratio` & <b>.")),
            "Eqs. 8, 9 and 13 print “" + kSpan + "<i>T</i> − <i>v</i></span>” for the product " +
                kSpan +
                "<i>T</i>·<i>v</i></span>; see <code>planner.blend_ratio</code> &amp; "
                "&lt;b&gt;.");
}

TEST(MathHtml, ABraceAsTallAsItsRows) {
  // A row with a fraction counts two lines: 2 + 1 + 2 = 5 pieces.
  const std::string html =
      equationHtml(parseEquation("f = \\cases{\\frac{a}{b} & x \\\\ c & y \\\\ \\frac{d}{e} & z}"));
  EXPECT_NE(html.find(">⎧<br/>⎪<br/>⎨<br/>⎪<br/>⎩<"), std::string::npos) << html;
}

}  // namespace
}  // namespace trajlab
