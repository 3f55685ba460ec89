#include "teach/math_markup.h"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <utility>

#include "common/error.h"
#include "common/message_text.h"
#include "io/text_table.h"

namespace trajlab {

namespace {

using Kind = MathNode::Kind;

// The bytes of the character at text[i] (1 for a byte that starts none).
size_t characterLength(std::string_view text, size_t i) {
  return std::max<size_t>(1, utf8CharacterLength(text, i));
}

MathNode textNode(Kind kind, std::string text) {
  MathNode node;
  node.kind = kind;
  node.text = std::move(text);
  return node;
}

// Characters gathered for a text node of `kind`, appended to a row when something else comes.
struct PendingText {
  Kind kind;
  std::string text;
  void flushInto(MathRow& row) {
    if (!text.empty()) row.push_back(textNode(kind, std::move(text)));
    text.clear();
  }
};

// Where a row of a formula stands: what ends it and what it may hold.
struct Context {
  std::string_view stops;  // characters that end the row (left for the caller)
  bool fractions = false;  // \frac allowed (equations)
  bool cases = false;      // \cases allowed (an equation's cell)
  bool rowBreak = false;   // "\\" ends the row (a cell of \cases)
};

constexpr Context kInline{"$", false, false, false};
constexpr Context kScriptGroup{"}", false, false, false};
constexpr Context kEquationCell{"&\n", true, true, false};
constexpr Context kFractionPart{"}", true, false, false};
constexpr Context kCasesCell{"&}", true, false, true};

// Characters that never stand for themselves in a formula.
constexpr std::string_view kSpecial = "_^\\{}$&\n";

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  MathRow prose() {
    MathRow out;
    PendingText plain{Kind::Text, {}};
    const auto flush = [&] { plain.flushInto(out); };
    while (!atEnd()) {
      const char c = peek();
      if (c == '$') {
        flush();
        ++pos_;
        MathNode formula;
        formula.kind = Kind::Formula;
        formula.parts.push_back(row(kInline));
        expect('$', "to close the formula");
        out.push_back(std::move(formula));
      } else if (c == '`') {
        flush();
        const size_t end = text_.find('`', pos_ + 1);
        if (end == std::string_view::npos) fail("'`' without its closing '`'");
        out.push_back(textNode(Kind::Code, std::string(text_.substr(pos_ + 1, end - pos_ - 1))));
        pos_ = end + 1;
      } else if (std::string_view("_^\\{}").find(c) != std::string_view::npos) {
        fail(std::string("'") + c + "' outside a formula (formulas go between $ and $)");
      } else {
        plain.text += take();
      }
    }
    flush();
    return out;
  }

  MathGrid equation() {
    MathGrid grid(1);
    while (true) {
      grid.back().push_back(trimmed(row(kEquationCell)));
      if (atEnd()) return grid;
      if (text_[pos_++] == '\n') grid.emplace_back();
    }
  }

 private:
  bool atEnd() const { return pos_ >= text_.size(); }
  char peek() const { return text_[pos_]; }
  bool rowBreakNext() const { return text_.substr(pos_, 2) == "\\\\"; }

  // The next UTF-8 character, consumed.
  std::string take() {
    const size_t n = characterLength(text_, pos_);
    std::string c(text_.substr(pos_, n));
    pos_ += n;
    return c;
  }

  [[noreturn]] void fail(const std::string& problem) const {
    throw Error("markup: " + problem + " at character " +
                std::to_string(displayWidth(text_.substr(0, pos_)) + 1) + " of \"" +
                printable(text_, 200) + "\"");
  }

  void expect(char c, const std::string& why) {
    if (atEnd() || peek() != c) fail(std::string("'") + c + "' expected " + why);
    ++pos_;
  }

  // A formula row up to one of the context's stops (or the end of the text).
  MathRow row(const Context& context) {
    MathRow out;
    PendingText symbols{Kind::Symbols, {}};
    const auto flush = [&] { symbols.flushInto(out); };
    while (!atEnd()) {
      const char c = peek();
      if (context.stops.find(c) != std::string_view::npos) break;
      if (rowBreakNext()) {
        if (context.rowBreak) break;
        fail("'\\\\' outside \\cases");
      }
      switch (c) {
        case '_':
        case '^': {
          flush();
          ++pos_;
          MathNode script;
          script.kind = c == '_' ? Kind::Subscript : Kind::Superscript;
          script.parts.push_back(scriptRow(c));
          out.push_back(std::move(script));
          break;
        }
        case '\\':
          flush();
          out.push_back(command(context));
          break;
        case '{':
          fail("'{' without a command (a group follows _, ^ or \\frac, \\cases, \\text)");
        case '}':
          fail("'}' without its '{'");
        case '$':
          fail("'$' inside an equation (an equation is a formula already)");
        case '&':
          fail("'&' outside an equation's line or \\cases");
        case '\n':
          fail("a line break inside a formula");
        case '-':
          ++pos_;
          symbols.text += "−";
          break;
        default:
          symbols.text += take();
      }
    }
    flush();
    return out;
  }

  // The script after '_' or '^': a {group} or one character.
  MathRow scriptRow(char mark) {
    if (atEnd() || peek() == ' ' || kSpecial.find(peek()) != std::string_view::npos) {
      if (!atEnd() && peek() == '{') return group(kScriptGroup);
      fail(std::string("'") + mark + "' without its script (one character or a {group})");
    }
    const std::string c = take();
    return {textNode(Kind::Symbols, c == "-" ? "−" : c)};
  }

  // "{row}".
  MathRow group(const Context& context) {
    expect('{', "to open a group");
    MathRow inside = row(context);
    expect('}', "to close the group");
    return inside;
  }

  MathNode command(const Context& context) {
    ++pos_;  // the backslash
    const size_t start = pos_;
    while (!atEnd() && std::isalpha(static_cast<unsigned char>(peek()))) ++pos_;
    const std::string name(text_.substr(start, pos_ - start));
    MathNode node;
    if (name == "frac") {
      if (!context.fractions) fail("\\frac inside a line of text or a script (write a/b there)");
      node.kind = Kind::Fraction;
      node.parts.push_back(group(kFractionPart));
      node.parts.push_back(group(kFractionPart));
    } else if (name == "cases") {
      if (!context.cases) fail("\\cases elsewhere than in an equation's cell");
      node.kind = Kind::Cases;
      node.grid = casesRows();
    } else if (name == "text") {
      node.kind = Kind::Words;
      expect('{', "after \\text");
      while (!atEnd() && std::string_view("{}\\$\n").find(peek()) == std::string_view::npos)
        node.text += take();
      expect('}', "to close \\text (words only inside)");
    } else if (name == "quad") {
      node.kind = Kind::Quad;
    } else {
      pos_ = start - 1;
      fail("unknown command '\\" + name + "' (known: \\frac, \\cases, \\text, \\quad)");
    }
    return node;
  }

  // `row` without the spaces at its ends: cells are set apart by their alignment ("f(u) &= …",
  // "\\ " before a row of \cases).
  static MathRow trimmed(MathRow row) {
    if (!row.empty() && row.front().kind == Kind::Symbols)
      row.front().text.erase(0, row.front().text.find_first_not_of(' '));
    if (!row.empty() && row.back().kind == Kind::Symbols)
      row.back().text.erase(row.back().text.find_last_not_of(' ') + 1);
    std::erase_if(row, [](const MathNode& n) { return n.kind == Kind::Symbols && n.text.empty(); });
    return row;
  }

  // "{value & condition \\ value & condition …}".
  MathGrid casesRows() {
    expect('{', "after \\cases");
    MathGrid rows(1);
    while (true) {
      rows.back().push_back(trimmed(row(kCasesCell)));
      if (atEnd()) fail("'}' expected to close \\cases");
      if (peek() == '}') break;
      if (peek() == '&') {
        if (rows.back().size() == 2) fail("a third cell in a row of \\cases (value & condition)");
        ++pos_;
      } else {  // "\\"
        pos_ += 2;
        rows.emplace_back();
      }
    }
    ++pos_;
    return rows;
  }

  std::string_view text_;
  size_t pos_ = 0;
};

// --- Plain Unicode ---

using CharacterMap = std::vector<std::pair<std::string_view, std::string_view>>;

const CharacterMap kSubscripts{
    {"0", "₀"}, {"1", "₁"}, {"2", "₂"}, {"3", "₃"}, {"4", "₄"}, {"5", "₅"}, {"6", "₆"}, {"7", "₇"},
    {"8", "₈"}, {"9", "₉"}, {"+", "₊"}, {"−", "₋"}, {"=", "₌"}, {"(", "₍"}, {")", "₎"}, {"a", "ₐ"},
    {"e", "ₑ"}, {"h", "ₕ"}, {"i", "ᵢ"}, {"j", "ⱼ"}, {"k", "ₖ"}, {"l", "ₗ"}, {"m", "ₘ"}, {"n", "ₙ"},
    {"o", "ₒ"}, {"p", "ₚ"}, {"r", "ᵣ"}, {"s", "ₛ"}, {"t", "ₜ"}, {"u", "ᵤ"}, {"v", "ᵥ"}, {"x", "ₓ"}};
const CharacterMap kSuperscripts{{"0", "⁰"}, {"1", "¹"}, {"2", "²"}, {"3", "³"}, {"4", "⁴"},
                                 {"5", "⁵"}, {"6", "⁶"}, {"7", "⁷"}, {"8", "⁸"}, {"9", "⁹"},
                                 {"+", "⁺"}, {"−", "⁻"}, {"=", "⁼"}, {"(", "⁽"}, {")", "⁾"},
                                 {"i", "ⁱ"}, {"n", "ⁿ"}};

std::string inlinePlain(const MathRow& row);

// `text` with every character replaced from `map`; empty when one has no replacement.
std::string mapped(std::string_view text, const CharacterMap& map) {
  std::string out;
  for (size_t i = 0; i < text.size();) {
    const size_t n = characterLength(text, i);
    const auto it = std::find_if(map.begin(), map.end(),
                                 [&](const auto& p) { return p.first == text.substr(i, n); });
    if (it == map.end()) return "";
    out += it->second;
    i += n;
  }
  return out;
}

// A script as Unicode sub/superscript characters, else as markup: "_b", "_left", "_{b,1}".
std::string scriptPlain(const MathRow& script, const CharacterMap& map, char mark) {
  const std::string text = inlinePlain(script);
  const bool symbolsOnly = std::all_of(script.begin(), script.end(), [](const MathNode& n) {
    return n.kind == Kind::Symbols || n.kind == Kind::Words;
  });
  if (const std::string unicode = symbolsOnly ? mapped(text, map) : ""; !unicode.empty())
    return unicode;
  const bool word = std::all_of(text.begin(), text.end(),
                                [](char c) { return std::isalnum(static_cast<unsigned char>(c)); });
  return word ? mark + text : mark + ("{" + text + "}");
}

// Whether `text` is one bracketed group: "(…)" or "[…]" whose first bracket closes at the end.
bool bracketed(const std::string& text) {
  if (text.size() < 2 || (text.front() != '(' && text.front() != '[')) return false;
  int depth = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    depth += (text[i] == '(' || text[i] == '[') - (text[i] == ')' || text[i] == ']');
    if (depth == 0) return i + 1 == text.size();
  }
  return false;
}

// A fraction's operand: as it is when, but for its last scripts, it is one symbol or bracketed
// already ("T_b", "(τ − t_f)²"), else in parentheses.
std::string operandPlain(const MathRow& operand) {
  const std::string text = inlinePlain(operand);
  auto baseEnd = operand.end();
  while (baseEnd != operand.begin() && (std::prev(baseEnd)->kind == Kind::Subscript ||
                                        std::prev(baseEnd)->kind == Kind::Superscript))
    --baseEnd;
  const std::string base = inlinePlain(MathRow(operand.begin(), baseEnd));
  return displayWidth(base) == 1 || bracketed(base) ? text : "(" + text + ")";
}

// A fraction on one line: a/b, ½ for one half.
std::string fractionPlain(const MathNode& fraction) {
  const std::string numerator = operandPlain(fraction.parts[0]);
  const std::string denominator = operandPlain(fraction.parts[1]);
  return numerator == "1" && denominator == "2" ? "½" : numerator + "/" + denominator;
}

std::string inlinePlain(const MathRow& row) {
  std::string out;
  for (size_t i = 0; i < row.size(); ++i) {
    const MathNode& node = row[i];
    switch (node.kind) {
      case Kind::Text:
      case Kind::Code:
      case Kind::Symbols:
      case Kind::Words:
        out += node.text;
        break;
      case Kind::Formula:
        out += inlinePlain(node.parts[0]);
        break;
      case Kind::Quad:
        out += "   ";
        break;
      case Kind::Subscript:
        out += scriptPlain(node.parts[0], kSubscripts, '_');
        break;
      case Kind::Superscript:
        out += scriptPlain(node.parts[0], kSuperscripts, '^');
        break;
      case Kind::Fraction: {
        // A factor follows: "(T_b/Tₐ)(Θ_b − Θₐ)", not "T_b/Tₐ(Θ_b − Θₐ)".
        const std::string next = i + 1 < row.size() ? inlinePlain({row[i + 1]}) : "";
        const std::string fraction = fractionPlain(node);
        const bool factorFollows =
            !next.empty() && std::string_view(" ,;)]").find(next[0]) == std::string_view::npos;
        out += factorFollows && fraction != "½" ? "(" + fraction + ")" : fraction;
        break;
      }
      case Kind::Cases:
        throw Error("markup: \\cases inside a line (the parser allows it only in an equation)");
    }
  }
  return out;
}

// Lines of text side by side: a block.
using Block = std::vector<std::string>;

size_t blockWidth(const Block& block) {
  size_t width = 0;
  for (const std::string& line : block) width = std::max(width, displayWidth(line));
  return width;
}

std::string padded(const std::string& text, size_t width) {
  return text + std::string(width - std::min(width, displayWidth(text)), ' ');
}

// `right` beside `left`, tops aligned.
Block beside(const Block& left, const Block& right) {
  const size_t width = blockWidth(left);
  Block out(std::max(left.size(), right.size()));
  for (size_t i = 0; i < out.size(); ++i)
    out[i] = padded(i < left.size() ? left[i] : "", width) + (i < right.size() ? right[i] : "");
  return out;
}

// The brace piece of row `r` of `rows`: ⎧ ⎨ ⎩ with ⎪ between, "{" for one row.
std::string bracePiece(size_t r, size_t rows) {
  if (rows == 1) return "{";
  if (r == 0) return "⎧";
  if (r + 1 == rows) return "⎩";
  return r == (rows - 1) / 2 ? "⎨" : "⎪";
}

Block casesPlain(const MathGrid& rows) {
  size_t valueWidth = 0;
  for (const auto& cells : rows)
    valueWidth = std::max(valueWidth, displayWidth(inlinePlain(cells[0])));
  Block out;
  for (size_t r = 0; r < rows.size(); ++r) {
    std::string line = bracePiece(r, rows.size()) + " ";
    if (rows[r].size() == 1)
      line += inlinePlain(rows[r][0]);
    else
      line += padded(inlinePlain(rows[r][0]), valueWidth) + "   " + inlinePlain(rows[r][1]);
    out.push_back(line);
  }
  return out;
}

// A cell: its inline pieces on one line, a \cases as a block beside them.
Block cellPlain(const MathRow& cell) {
  Block out{""};
  MathRow run;
  const auto flush = [&] {
    if (!run.empty()) out = beside(out, {inlinePlain(run)});
    run.clear();
  };
  for (const MathNode& node : cell) {
    if (node.kind != Kind::Cases) {
      run.push_back(node);
      continue;
    }
    flush();
    out = beside(out, casesPlain(node.grid));
  }
  flush();
  return out;
}

std::string trimmedRight(std::string line) {
  line.erase(line.find_last_not_of(' ') + 1);
  return line;
}

}  // namespace

MathRow parseProse(std::string_view text) {
  return Parser(text).prose();
}

MathGrid parseEquation(std::string_view text) {
  return Parser(text).equation();
}

std::string plainText(const MathRow& prose) {
  return inlinePlain(prose);
}

std::string plainText(const MathGrid& equation) {
  // Column widths over the lines that have more than one cell (aligned lines).
  std::vector<size_t> widths;
  for (const auto& line : equation)
    for (size_t c = 0; line.size() > 1 && c < line.size(); ++c) {
      if (widths.size() <= c) widths.push_back(0);
      widths[c] = std::max(widths[c], blockWidth(cellPlain(line[c])));
    }
  std::string out;
  bool first = true;
  for (const auto& line : equation) {
    Block block{""};
    size_t start = 0;  // where the column begins
    for (size_t c = 0; c < line.size(); ++c) {
      Block cell = cellPlain(line[c]);
      if (line.size() > 1) {
        // Columns alternate right and left alignment, as in TeX's align: "C₀ = …" under
        // "f(u) = …".
        if (c % 2 == 0) {
          const std::string indent(widths[c] - blockWidth(cell), ' ');
          for (std::string& l : cell) l = indent + l;
        }
        for (std::string& l : block) l = padded(l, start);
        start += widths[c] + 1;  // a space between the cells
      }
      block = beside(block, cell);
    }
    for (const std::string& l : block) {
      out += (first ? "" : "\n") + trimmedRight(l);
      first = false;
    }
  }
  return out;
}

}  // namespace trajlab
