#pragma once
// The number lists of SVG attributes (path data, transform, points): numbers in SVG's grammar
// ("1e-3", ".5.5" is .5 and .5, "-1-2" is -1 and -2), separated by white space and at most one
// comma, and the single-character flags of arcs ("11" is 1 and 1).

#include <string>
#include <string_view>

namespace trajlab {

class SvgNumbers {
 public:
  explicit SvgNumbers(std::string_view text) : text_(text) {}

  // Skips white space and commas; whether the text ends there.
  bool atEnd();
  // Whether a number starts at the next non-separator character.
  bool numberNext();
  // The next character after separators (0 at the end), not taken.
  char peek();
  // Takes one character (a command letter, a parenthesis).
  char take() { return text_[pos_++]; }
  // The next number; throws Error "\"x\" at character 7 is not a number" (or "is not a finite
  // number" for 1e400), characters counted from 1.
  double number();
  // The next arc flag, 0 or 1; throws Error "the arc flag at character 7 must be 0 or 1, not
  // \"2\"".
  bool flag();
  // The position (from 1) of the next character, for messages.
  std::size_t position() const { return pos_ + 1; }
  // The text from the next character on, shortened for a message ("L x y").
  std::string rest() const;

 private:
  void skipSeparators();
  std::string_view text_;
  std::size_t pos_ = 0;
};

}  // namespace trajlab
