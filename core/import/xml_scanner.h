#pragma once
// A small XML reader for SVG files: elements, their attributes (the five predefined entities and
// character references decoded) and their nesting, checked as it reads; text, comments, CDATA,
// processing instructions and the DOCTYPE are skipped (no entity of a DOCTYPE is expanded).
// Iterative, and elements nest at most `maxDepth` deep.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace trajlab {

struct XmlEvent {
  enum class Kind { Start, End };
  Kind kind = Kind::Start;
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;  // Start: in the order written
  int line = 0;                                                 // where its tag begins
  int depth = 0;  // Start: 1 for the root; End: the depth of the element it ends

  // The attribute's value, or nullptr.
  const std::string* attribute(std::string_view key) const;
};

class XmlScanner {
 public:
  XmlScanner(std::string_view text, int maxDepth) : text_(text), maxDepth_(maxDepth) {}
  // The next start or end of an element (a self-closing one gives both); false at the end of the
  // text. Throws Error "line 7: …" for what is not well formed: a tag never closed, an end tag that
  // closes another, elements deeper than maxDepth, an attribute without quotes, an unknown entity.
  bool next(XmlEvent& event);

 private:
  [[noreturn]] void fail(const std::string& why) const;
  void skipPast(std::string_view end, const std::string& what);
  void skipDoctype();
  std::string name();
  std::string decode(std::string_view raw, int line) const;
  void advance(std::size_t n);

  std::string_view text_;
  int maxDepth_;
  std::size_t pos_ = 0;
  int line_ = 1;
  std::vector<std::pair<std::string, int>> open_;  // the open elements and their lines
  bool pendingEnd_ = false;                        // a self-closing element's end is due
  XmlEvent pending_;
};

}  // namespace trajlab
