#include "explain/math_html.h"

#include <algorithm>

#include "common/message_text.h"

namespace trajlab {

namespace {

using Kind = MathNode::Kind;

constexpr const char* kSerif = "font-family: 'DejaVu Serif', serif;";
// Wide spaces that a QTextDocument keeps at a cell's start (it drops an em space there).
constexpr const char* kQuad = "&nbsp;&nbsp;&nbsp;&nbsp;";
constexpr const char* kThinSpace = "&#8201;";
// A formula never wraps inside: too narrow a dock scrolls sideways rather than break a fraction.
constexpr const char* kNoWrap = " style=\"white-space: nowrap;\"";

// A table in the formulas' font that adds no space around its cells' contents.
std::string tableOpen(const std::string& style = "") {
  return std::string("<table cellspacing=\"0\" cellpadding=\"0\" style=\"") + kSerif + style +
         "\">";
}

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else
      out += c;
  }
  return out;
}

// Whether the UTF-8 character at text[i] is a variable: a Latin letter or lower-case Greek (α–ω).
bool isVariable(const std::string& text, size_t i) {
  const auto b = static_cast<unsigned char>(text[i]);
  if ((b >= 'a' && b <= 'z') || (b >= 'A' && b <= 'Z')) return true;
  if (i + 1 >= text.size()) return false;
  const auto b2 = static_cast<unsigned char>(text[i + 1]);
  return (b == 0xCE && b2 >= 0xB1) || (b == 0xCF && b2 <= 0x89);  // U+03B1 … U+03C9
}

// Formula characters: runs of variables in <i>, the rest upright.
std::string symbolsHtml(const std::string& text) {
  std::string out;
  bool italic = false;
  for (size_t i = 0; i < text.size();) {
    const size_t n = std::max<size_t>(1, utf8CharacterLength(text, i));
    const bool variable = isVariable(text, i);
    if (variable != italic) out += variable ? "<i>" : "</i>";
    italic = variable;
    out += escaped(text.substr(i, n));
    i += n;
  }
  return italic ? out + "</i>" : out;
}

// A formula's pieces on one line (no fraction or cases among them).
std::string runHtml(const MathRow& row) {
  std::string out;
  for (const MathNode& node : row) {
    switch (node.kind) {
      case Kind::Symbols:
        out += symbolsHtml(node.text);
        break;
      case Kind::Text:
      case Kind::Words:
        out += escaped(node.text);
        break;
      case Kind::Code:
        out += "<code>" + escaped(node.text) + "</code>";
        break;
      case Kind::Formula:
        out += std::string("<span style=\"") + kSerif + "\">" + runHtml(node.parts[0]) + "</span>";
        break;
      case Kind::Quad:
        out += kQuad;
        break;
      case Kind::Subscript:
        out += "<sub>" + runHtml(node.parts[0]) + "</sub>";
        break;
      case Kind::Superscript:
        out += "<sup>" + runHtml(node.parts[0]) + "</sup>";
        break;
      case Kind::Fraction:
      case Kind::Cases:
        break;  // never on a run: cellHtml puts them in cells of their own
    }
  }
  return out;
}

// `html` with the spaces at its ends kept: HTML drops blanks at a cell's edges.
std::string keptEdges(std::string html) {
  size_t lead = 0;
  while (lead < html.size() && html[lead] == ' ') ++lead;
  size_t trail = 0;
  while (trail < html.size() - lead && html[html.size() - 1 - trail] == ' ') ++trail;
  std::string out;
  for (size_t i = 0; i < lead; ++i) out += "&nbsp;";
  out += html.substr(lead, html.size() - lead - trail);
  for (size_t i = 0; i < trail; ++i) out += "&nbsp;";
  return out;
}

std::string cellHtml(const MathRow& row);

std::string middleCell(const std::string& html) {
  return std::string("<td valign=\"middle\"") + kNoWrap + ">" + html + "</td>";
}

// The numerator over a rule over the denominator; a thin space each side lets the rule stand out.
std::string fractionHtml(const MathNode& fraction) {
  return tableOpen(" border-collapse: collapse;") +
         "<tr><td align=\"center\" style=\"white-space: nowrap; border-bottom: 1px solid;\">" +
         kThinSpace + cellHtml(fraction.parts[0]) + kThinSpace +
         "</td></tr><tr><td align=\"center\"" + kNoWrap + ">" + kThinSpace +
         cellHtml(fraction.parts[1]) + kThinSpace + "</td></tr></table>";
}

// How many text lines a row of \cases takes: two with a fraction in it, else one.
int linesOf(const std::vector<MathRow>& cells) {
  for (const MathRow& cell : cells)
    for (const MathNode& node : cell)
      if (node.kind == Kind::Fraction) return 2;
  return 1;
}

// A brace as tall as `lines` text lines (made odd, at least 3): ⎧, ⎪…, ⎨, ⎪…, ⎩.
std::string braceHtml(int lines) {
  lines = std::max(3, lines | 1);
  std::string out = "⎧";
  for (int i = 1; i + 1 < lines; ++i)
    out += std::string("<br/>") + (2 * i + 1 == lines ? "⎨" : "⎪");
  return out + "<br/>⎩";
}

// The brace, then the rows of value and condition (a quad between).
std::string casesHtml(const MathNode& cases) {
  int lines = 0;
  std::string rows = tableOpen();
  for (const std::vector<MathRow>& cells : cases.grid) {
    lines += linesOf(cells);
    rows += "<tr>" + middleCell(cellHtml(cells[0]));
    if (cells.size() > 1) rows += middleCell(kQuad + cellHtml(cells[1]));
    rows += "</tr>";
  }
  // width 1: the brace's cell as narrow as its glyphs (else the table widens it).
  return std::string("<td valign=\"middle\" width=\"1\"") + kNoWrap + ">" + braceHtml(lines) +
         "</td>" + middleCell(rows + "</table>");
}

// A cell of a formula: its run as it is, or, with a fraction or cases in it, a one-row table of
// its pieces centred on one another.
std::string cellHtml(const MathRow& row) {
  const bool flat = std::none_of(row.begin(), row.end(), [](const MathNode& n) {
    return n.kind == Kind::Fraction || n.kind == Kind::Cases;
  });
  if (flat) return keptEdges(runHtml(row));
  std::string out = tableOpen() + "<tr>";
  MathRow run;
  const auto flush = [&] {
    if (!run.empty()) out += middleCell(keptEdges(runHtml(run)));
    run.clear();
  };
  for (const MathNode& node : row) {
    if (node.kind == Kind::Fraction) {
      flush();
      out += middleCell(fractionHtml(node));
    } else if (node.kind == Kind::Cases) {
      flush();
      out += casesHtml(node);
    } else {
      run.push_back(node);
    }
  }
  flush();
  return out + "</tr></table>";
}

}  // namespace

std::string proseHtml(const MathRow& prose) {
  return runHtml(prose);
}

std::string equationHtml(const MathGrid& equation, const std::string& background) {
  size_t columns = 0;
  for (const auto& line : equation) columns = std::max(columns, line.size());
  // 3 px around every cell, on `background`. The table stands at the left edge of the page: Qt
  // misplaces right-aligned cells of a table that is indented or nested in another's cell when a
  // line holds a fraction (a one-row table), so the shading is this table's own.
  std::string out = std::string("<table width=\"1\" cellspacing=\"0\" cellpadding=\"3\"") +
                    (background.empty() ? "" : " bgcolor=\"" + background + "\"") + " style=\"" +
                    kSerif + "\">";
  for (const auto& line : equation) {
    out += "<tr>";
    for (size_t c = 0; c < line.size(); ++c) {
      // Columns alternate right and left alignment (TeX's align); a lone cell spans the line.
      const bool right = line.size() > 1 && c % 2 == 0;
      const size_t span = c + 1 == line.size() ? columns - c : 1;
      out += std::string("<td valign=\"middle\" align=\"") + (right ? "right" : "left") + "\"" +
             (span > 1 ? " colspan=\"" + std::to_string(span) + "\"" : "") + kNoWrap + ">" +
             cellHtml(line[c]) + "</td>";
    }
    out += "</tr>";
  }
  return out + "</table>";
}

}  // namespace trajlab
