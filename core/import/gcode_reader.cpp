#include "import/gcode_reader.h"

#include <cctype>
#include <cmath>
#include <optional>
#include <string_view>

#include "common/error.h"
#include "common/file_io.h"
#include "common/message_text.h"
#include "import/import_text.h"
#include "import/piece_budget.h"

namespace trajlab {

namespace {

constexpr double kMetresPerInch = 0.0254;
constexpr double kMetresPerMillimetre = 0.001;

// One line's words: each letter's number, the G and M codes in order.
struct Block {
  std::optional<double> x, y, i, j, r, f;
  std::vector<double> g, m;
};

bool isNumberChar(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '+' || c == '-';
}

// A code as written: 2 → "G2", 91.1 → "G91.1".
std::string codeText(char letter, double value) {
  return std::string(1, letter) + fmt(value);
}

class GcodeParser {
 public:
  GcodeParser(const std::string& file, const ImportOptions& options)
      : file_(file), options_(options), budget_(file) {}

  Drawing parse(std::string_view text) {
    std::size_t lineNumber = 0;
    while (!text.empty() && !ended_) {
      const std::size_t newline = text.find('\n');
      std::string_view line = text.substr(0, newline);
      text = newline == std::string_view::npos ? std::string_view{} : text.substr(newline + 1);
      where_ = fileLine(file_, ++lineNumber);
      line_ = "line " + std::to_string(lineNumber);
      execute(words(line));
    }
    if (drawing_.paths.empty())
      throw Error(printable(file_, 200) +
                  ": no cut (G1, G2 or G3 moving in X or Y): nothing to follow");
    return std::move(drawing_);
  }

 private:
  // The words of a line, its comments and spaces dropped.
  Block words(std::string_view line) {
    std::string bare;
    bool inComment = false;
    for (char c : line) {
      if (inComment) {
        inComment = c != ')';
      } else if (c == '(') {
        inComment = true;
      } else if (c == ';') {
        break;
      } else if (c != ' ' && c != '\t' && c != '\r') {
        bare += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      }
    }
    if (inComment) throw Error(where_ + ": a comment opened with ( is not closed on its line");
    Block block;
    if (bare == "%") return block;
    std::size_t k = 0;
    while (k < bare.size()) {
      const char letter = bare[k++];
      if (!std::isalpha(static_cast<unsigned char>(letter)))
        throw Error(where_ + ": '" + printable(std::string(1, letter)) +
                    "' where a word (a letter and a number, such as G1 or X10) should begin");
      // The number: digits, sign and point, an exponent when one follows; NAN and INF are read so
      // that they are refused as numbers.
      std::size_t end = k;
      if (bare.compare(k, 3, "NAN") == 0 || bare.compare(k, 3, "INF") == 0) end = k + 3;
      while (end < bare.size() && isNumberChar(bare[end])) ++end;
      if (end < bare.size() && bare[end] == 'E' && end + 1 < bare.size() &&
          (isNumberChar(bare[end + 1]))) {
        end += 2;
        while (end < bare.size() && std::isdigit(static_cast<unsigned char>(bare[end]))) ++end;
      }
      if (end == k)
        throw Error(where_ + ": " + std::string(1, letter) + " without a number (words are a " +
                    "letter and a number, such as G1 or X10)");
      const double value =
          finiteNumber(std::string_view(bare).substr(k, end - k), where_, std::string(1, letter));
      k = end;
      store(block, letter, value);
    }
    return block;
  }

  void store(Block& block, char letter, double value) {
    switch (letter) {
      case 'G':
        block.g.push_back(value);
        return;
      case 'M':
        block.m.push_back(value);
        return;
      case 'X':
        block.x = value;
        return;
      case 'Y':
        block.y = value;
        return;
      case 'I':
        block.i = value;
        return;
      case 'J':
        block.j = value;
        return;
      case 'R':
        block.r = value;
        return;
      case 'F':
        block.f = value;
        return;
      case 'N':
      case 'S':
      case 'T':
      case 'Z':
        return;  // line number, spindle, tool, height
      default:
        throw Error(where_ + ": " + codeText(letter, value) +
                    " is not read (the words read: G, M, " + "N, X, Y, Z, I, J, R, F, S, T)");
    }
  }

  // The modal settings first, then the motion.
  void execute(const Block& block) {
    std::optional<int> motion;
    for (double g : block.g) {
      if (g == 0 || g == 1 || g == 2 || g == 3)
        motion = static_cast<int>(g);
      else if (g == 17)
        continue;
      else if (g == 20)
        unit_ = kMetresPerInch;
      else if (g == 21)
        unit_ = kMetresPerMillimetre;
      else if (g == 90)
        incremental_ = false;
      else if (g == 91)
        incremental_ = true;
      else if (g == 18 || g == 19)
        throw Error(where_ + ": " + codeText('G', g) + ": only the XY plane (G17) is read");
      else
        throw Error(where_ + ": " + codeText('G', g) + " is not read (the G codes read: G0, G1, " +
                    "G2, G3, G17, G20, G21, G90, G91)");
    }
    for (double m : block.m) {
      if (m == 2 || m == 30)
        ended_ = true;
      else if (!(m == 0 || m == 1 || (m >= 3 && m <= 9 && m == std::floor(m))))
        throw Error(where_ + ": " + codeText('M', m) + " is not read (the M codes read: M0–M9, " +
                    "M30)");
    }
    if (block.f) {
      if (!(*block.f > 0))
        throw Error(where_ + ": F = " + fmt(*block.f) + " must be positive (a feed rate)");
      if (drawing_.speed == 0) drawing_.speed = *block.f * scale() / 60;
    }
    if (motion) motion_ = *motion;
    const bool moves = block.x || block.y;
    const bool arcWords = block.i || block.j || block.r;
    if (!moves && !arcWords) return;
    if (motion_ < 0) throw Error(where_ + ": X or Y before any motion code (G0, G1, G2 or G3)");
    if (arcWords && motion_ < 2)
      throw Error(where_ + ": I, J or R with G" + std::to_string(motion_) +
                  ": they belong to arcs (G2, G3)");
    // The end, in file units.
    Vec2 end = position_;
    if (block.x) end.x() = incremental_ ? position_.x() + *block.x : *block.x;
    if (block.y) end.y() = incremental_ ? position_.y() + *block.y : *block.y;
    if (motion_ == 0) {
      if (end != position_) cutting_ = false;  // a rapid over the part: the next cut starts anew
      position_ = end;
      return;
    }
    if (motion_ == 1) {
      if (end == position_) return;  // a plunge: no XY motion
      add({PathPiece::Kind::Line, metres(end, "the end"), Vec2::Zero(), true});
    } else {
      add(arcPiece(block, end));
    }
    position_ = end;
  }

  // G2/G3 from the position to `end` (file units), the centre by I/J or by R.
  PathPiece arcPiece(const Block& block, const Vec2& end) {
    const bool ccw = motion_ == 3;
    const std::string code = ccw ? "G3" : "G2";
    PathPiece piece{PathPiece::Kind::Arc, metres(end, "the end"), Vec2::Zero(), ccw};
    const Vec2 from = metres(position_, "the start");
    if (block.r) {
      if (block.i || block.j)
        throw Error(where_ + ": " + code + " with both R and I/J: give one of them");
      // R: the centre on the chord's bisector, on the side that makes the shorter arc (R > 0)
      // or the longer (R < 0).
      const double radius = std::abs(*block.r) * scale();
      const Vec2 chord = piece.end - from;
      const double half = chord.norm() / 2;
      if (half == 0)
        throw Error(where_ + ": " + code + " R" + fmt(*block.r) +
                    " ends where it starts: an R arc cannot be a full circle (give I/J)");
      if (!(half - radius <= kArcRadiusTolerance * std::max(1.0, radius)))
        throw Error(where_ + ": " + code + " R" + fmt(*block.r) + ": the end is " +
                    fmt(2 * half / scale()) + " file units from the start, more than the " +
                    "diameter " + fmt(2 * radius / scale()) +
                    ": no circle of that radius joins them");
      const double height = std::sqrt(std::max(0.0, radius * radius - half * half));
      const Vec2 left = Vec2(-chord.y(), chord.x()) / chord.norm();
      const bool centreLeft = ccw != (*block.r < 0);
      piece.center = from + chord / 2 + (centreLeft ? height : -height) * left;
    } else {
      if (!block.i && !block.j)
        throw Error(where_ + ": " + code + " without I, J or R: an arc needs its centre");
      const Vec2 offset(block.i.value_or(0), block.j.value_or(0));
      piece.center = metres(position_ + offset, "the centre");
      const std::string problem = arcRadiusProblem(from, piece);
      if (!problem.empty()) throw Error(where_ + ": " + code + ": " + problem);
    }
    return piece;
  }

  // A piece of the current sub-path, which it starts after a rapid or at the first cut.
  void add(const PathPiece& piece) {
    budget_.take(1, line_);
    if (!cutting_) {
      SubPath path;
      path.start = metres(position_, "the start");
      path.where = "line " + where_.substr(where_.rfind(':') + 1);
      drawing_.paths.push_back(std::move(path));
      cutting_ = true;
    }
    drawing_.paths.back().pieces.push_back(piece);
  }

  double scale() const { return options_.scale > 0 ? options_.scale : unit_; }
  Vec2 metres(const Vec2& p, const std::string& name) const {
    return fileToMetres(p, Vec2::Constant(scale()), options_.origin, where_, name);
  }

  const std::string& file_;
  const ImportOptions& options_;
  std::string where_;
  std::string line_;  // "line 12", as the piece budget names it
  Drawing drawing_;
  double unit_ = kMetresPerMillimetre;  // metres per file unit (G20/G21)
  bool incremental_ = false;            // G91
  int motion_ = -1;                     // the modal motion code, −1 before any
  Vec2 position_ = Vec2::Zero();        // in file units
  bool cutting_ = false;                // a sub-path is open
  bool ended_ = false;                  // M2/M30 read
  PieceBudget budget_;                  // pieces in the whole drawing
};

}  // namespace

Drawing parseGcode(const std::string& text, const std::string& file, const ImportOptions& options) {
  return GcodeParser(file, options).parse(text);
}

Drawing readGcode(const std::string& file, const ImportOptions& options) {
  return parseGcode(readFile(file), file, options);
}

}  // namespace trajlab
