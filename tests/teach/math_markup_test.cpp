// core/teach's markup: prose and equations parsed, printed as plain Unicode, and bad markup
// refused with the place and the rule.

#include "teach/math_markup.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "plan/method_info.h"
#include "teach/method_explanation.h"

namespace trajlab {
namespace {

std::string prosePlain(const std::string& text) {
  return plainText(parseProse(text));
}

std::string equationPlain(const std::string& text) {
  return plainText(parseEquation(text));
}

std::string refusal(const std::string& text, bool equation = false) {
  try {
    if (equation)
      parseEquation(text);
    else
      parseProse(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "accepted";
}

TEST(MathMarkup, ScriptsAsUnicodeWhereItHasThem) {
  EXPECT_EQ(prosePlain("the knot $P_{i−1}$ at $t_0$, $u^2$"), "the knot Pᵢ₋₁ at t₀, u²");
  // No subscript b or f in Unicode: kept as markup, braces only around more than a word.
  EXPECT_EQ(prosePlain("$t_b$, $m_{\\text{left}}$, $x_{b,1}$"), "t_b, m_left, x_{b,1}");
  // '-' in a formula is the minus sign; outside one it stays a hyphen.
  EXPECT_EQ(prosePlain("block-end $v_{n-1} = -a$"), "block-end vₙ₋₁ = −a");
  // Setting keys are shown as they are, underscores and all.
  EXPECT_EQ(prosePlain("$r$ = `planner.blend_ratio`"), "r = planner.blend_ratio");
}

TEST(MathMarkup, FractionsOnOneLine) {
  EXPECT_EQ(equationPlain("m_i = \\frac{Δ_i}{T_{i−1}}"), "mᵢ = Δᵢ/Tᵢ₋₁");
  EXPECT_EQ(equationPlain("\\frac{τ^2}{2t_b} + \\frac{(τ − t_f)^2}{2}"),
            "τ²/(2t_b) + (τ − t_f)²/2");
  // A fraction followed by a factor is bracketed; one half is ½.
  EXPECT_EQ(equationPlain("v = \\frac{3\\frac{T_b}{T_a}(Θ_b − Θ_a)}{2(T_a + T_b)}"),
            "v = (3(T_b/Tₐ)(Θ_b − Θₐ))/(2(Tₐ + T_b))");
  EXPECT_EQ(equationPlain("v = \\frac{1}{2}(m_a + m_b)"), "v = ½(mₐ + m_b)");
}

TEST(MathMarkup, AlignedLinesAndCases) {
  EXPECT_EQ(equationPlain("f(u) &= C_0 + C_1u\nC_1 &= T·v_0\\quad(1)"),
            "f(u) = C₀ + C₁u\n"
            "  C₁ = T·v₀   (1)");
  EXPECT_EQ(equationPlain("f(τ) &= \\cases{a & 0 ≤ τ ≤ t_b \\\\ bb + c & t_b ≤ τ \\\\ d & τ ≥ 1}"),
            "f(τ) = ⎧ a        0 ≤ τ ≤ t_b\n"
            "       ⎨ bb + c   t_b ≤ τ\n"
            "       ⎩ d        τ ≥ 1");
}

TEST(MathMarkup, ParsedIntoATree) {
  const MathRow row = parseProse("at $v_{n−1}$");
  ASSERT_EQ(row.size(), 2u);
  EXPECT_EQ(row[0].kind, MathNode::Kind::Text);
  ASSERT_EQ(row[1].kind, MathNode::Kind::Formula);
  const MathRow& formula = row[1].parts[0];
  ASSERT_EQ(formula.size(), 2u);
  EXPECT_EQ(formula[0].text, "v");
  ASSERT_EQ(formula[1].kind, MathNode::Kind::Subscript);
  EXPECT_EQ(formula[1].parts[0][0].text, "n−1");

  const MathGrid grid = parseEquation("a &= \\frac{1}{b}\nc");
  ASSERT_EQ(grid.size(), 2u);
  ASSERT_EQ(grid[0].size(), 2u);
  EXPECT_EQ(grid[0][0][0].text, "a");  // the space before '&' dropped
  EXPECT_EQ(grid[0][1][1].kind, MathNode::Kind::Fraction);
  EXPECT_EQ(grid[1].size(), 1u);
}

TEST(MathMarkup, BadMarkupIsRefusedWithThePlaceAndTheRule) {
  EXPECT_EQ(refusal("v_0 = 0"),
            "markup: '_' outside a formula (formulas go between $ and $) at character 2 of "
            "\"v_0 = 0\"");
  EXPECT_EQ(refusal("at $v_0"),
            "markup: '$' expected to close the formula at character 8 of "
            "\"at $v_0\"");
  EXPECT_EQ(refusal("\\sqrt{2}", true),
            "markup: unknown command '\\sqrt' (known: \\frac, \\cases, \\text, \\quad) at "
            "character 1 of \"\\sqrt{2}\"");
  EXPECT_EQ(refusal("$\\frac{1}{2}$"),
            "markup: \\frac inside a line of text or a script (write a/b there) at character 7 "
            "of \"$\\frac{1}{2}$\"");
  EXPECT_EQ(refusal("x_ = 1", true),
            "markup: '_' without its script (one character or a {group}) at character 3 of "
            "\"x_ = 1\"");
  EXPECT_EQ(refusal("\\cases{a & b", true),
            "markup: '}' expected to close \\cases at character 13 of \"\\cases{a & b\"");
  EXPECT_EQ(refusal("a \\\\ b", true),
            "markup: '\\\\' outside \\cases at character 3 of \"a \\\\ b\"");
  EXPECT_EQ(refusal("\\frac{1}{\\cases{a}}", true),
            "markup: \\cases elsewhere than in an equation's cell at character 16 of "
            "\"\\frac{1}{\\cases{a}}\"");
  EXPECT_EQ(refusal("x^{2", true),
            "markup: '}' expected to close the group at character 5 of "
            "\"x^{2\"");
}

// Every method's explanation parses (explain() checks it) and prints without markup.
TEST(MathMarkup, EveryExplanationPrintsWithoutMarkup) {
  for (const MethodInfo& info : allMethods()) {
    SCOPED_TRACE(std::string(info.id));
    const MethodExplanation& e = explain(info.method);
    std::vector<std::string> printed{prosePlain(e.summary), prosePlain(e.boundaryConditions),
                                     prosePlain(e.continuity), prosePlain(e.lookaheadWhy),
                                     prosePlain(e.paperFinding)};
    for (const std::string& s : e.segments) printed.push_back(prosePlain(s));
    for (const std::string& s : e.misprints) printed.push_back(prosePlain(s));
    for (const Equation& eq : e.equations) {
      printed.push_back(prosePlain(eq.name));
      printed.push_back(equationPlain(eq.text));
    }
    for (const std::string& text : printed)
      for (const char* markup : {"$", "\\", "{", "}", "^", "`", "&"})
        EXPECT_EQ(text.find(markup), std::string::npos) << markup << " in " << text;
  }
}

}  // namespace
}  // namespace trajlab
