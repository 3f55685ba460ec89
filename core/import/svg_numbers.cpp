#include "import/svg_numbers.h"

#include <charconv>
#include <cmath>

#include "common/error.h"
#include "common/message_text.h"

namespace trajlab {
namespace {

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}
bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f';
}

}  // namespace

void SvgNumbers::skipSeparators() {
  while (pos_ < text_.size() && (isSpace(text_[pos_]) || text_[pos_] == ',')) ++pos_;
}

bool SvgNumbers::atEnd() {
  skipSeparators();
  return pos_ >= text_.size();
}

char SvgNumbers::peek() {
  skipSeparators();
  return pos_ < text_.size() ? text_[pos_] : '\0';
}

bool SvgNumbers::numberNext() {
  const char c = peek();
  return isDigit(c) || c == '.' || c == '-' || c == '+';
}

std::string SvgNumbers::rest() const {
  return printable(text_.substr(pos_), 20);
}

double SvgNumbers::number() {
  skipSeparators();
  // The number's extent by SVG's grammar: sign, digits, a fraction, an exponent with digits.
  const std::size_t start = pos_;
  std::size_t i = pos_;
  if (i < text_.size() && (text_[i] == '+' || text_[i] == '-')) ++i;
  const std::size_t digitsFrom = i;
  while (i < text_.size() && isDigit(text_[i])) ++i;
  bool digits = i > digitsFrom;
  if (i < text_.size() && text_[i] == '.') {
    const std::size_t fractionFrom = ++i;
    while (i < text_.size() && isDigit(text_[i])) ++i;
    digits = digits || i > fractionFrom;
  }
  if (digits && i < text_.size() && (text_[i] == 'e' || text_[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < text_.size() && (text_[j] == '+' || text_[j] == '-')) ++j;
    const std::size_t exponentFrom = j;
    while (j < text_.size() && isDigit(text_[j])) ++j;
    if (j > exponentFrom) i = j;
  }
  if (!digits) {
    // Show the whole word that stands where a number should.
    std::size_t end = start;
    while (end < text_.size() && !isSpace(text_[end]) && text_[end] != ',') ++end;
    throw Error("\"" + printable(text_.substr(start, std::max<std::size_t>(end - start, 1)), 20) +
                "\" at character " + std::to_string(start + 1) + " is not a number");
  }
  // from_chars (locale-independent) takes no '+'.
  const std::size_t from = text_[start] == '+' ? start + 1 : start;
  double value = 0;
  const auto [end, error] = std::from_chars(text_.data() + from, text_.data() + i, value);
  if (error != std::errc() || end != text_.data() + i || !std::isfinite(value))
    throw Error("\"" + printable(text_.substr(start, i - start), 20) + "\" at character " +
                std::to_string(start + 1) + " is not a finite number");
  pos_ = i;
  return value;
}

bool SvgNumbers::flag() {
  skipSeparators();
  if (pos_ < text_.size() && (text_[pos_] == '0' || text_[pos_] == '1'))
    return text_[pos_++] == '1';
  throw Error("the arc flag at character " + std::to_string(pos_ + 1) + " must be 0 or 1, not \"" +
              (pos_ < text_.size() ? printable(text_.substr(pos_, 1)) : std::string("")) + "\"");
}

}  // namespace trajlab
