#include "import/xml_scanner.h"

#include <charconv>

#include "common/error.h"
#include "common/message_text.h"

namespace trajlab {
namespace {

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}
bool isNameChar(char c) {
  return !isSpace(c) && c != '>' && c != '/' && c != '=' && c != '<' && c != '"' && c != '\'';
}

// The UTF-8 bytes of a code point.
std::string utf8(unsigned long c) {
  std::string s;
  if (c < 0x80) {
    s += static_cast<char>(c);
  } else if (c < 0x800) {
    s += static_cast<char>(0xC0 | (c >> 6));
    s += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    s += static_cast<char>(0xE0 | (c >> 12));
    s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    s += static_cast<char>(0xF0 | (c >> 18));
    s += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (c & 0x3F));
  }
  return s;
}

}  // namespace

const std::string* XmlEvent::attribute(std::string_view key) const {
  for (const auto& [k, v] : attributes)
    if (k == key) return &v;
  return nullptr;
}

void XmlScanner::fail(const std::string& why) const {
  throw Error("line " + std::to_string(line_) + ": " + why);
}

void XmlScanner::advance(std::size_t n) {
  for (std::size_t end = std::min(text_.size(), pos_ + n); pos_ < end; ++pos_)
    if (text_[pos_] == '\n') ++line_;
}

void XmlScanner::skipPast(std::string_view end, const std::string& what) {
  const std::size_t at = text_.find(end, pos_);
  if (at == std::string_view::npos) fail(what + " never ends (no \"" + std::string(end) + "\")");
  advance(at + end.size() - pos_);
}

void XmlScanner::skipDoctype() {
  // "<!DOCTYPE" … ">", with an internal subset in brackets skipped whole.
  while (pos_ < text_.size() && text_[pos_] != '>' && text_[pos_] != '[') advance(1);
  if (pos_ < text_.size() && text_[pos_] == '[') skipPast("]", "the DOCTYPE's internal subset");
  skipPast(">", "the DOCTYPE");
}

std::string XmlScanner::name() {
  const std::size_t from = pos_;
  while (pos_ < text_.size() && isNameChar(text_[pos_])) ++pos_;
  return std::string(text_.substr(from, pos_ - from));
}

std::string XmlScanner::decode(std::string_view raw, int line) const {
  std::string out;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] != '&') {
      out += raw[i];
      continue;
    }
    const std::size_t semicolon = raw.find(';', i);
    const std::string_view entity =
        raw.substr(i + 1, semicolon == std::string_view::npos ? 10 : semicolon - i - 1);
    static const std::pair<std::string_view, char> kPredefined[] = {
        {"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
    bool known = false;
    for (const auto& [key, c] : kPredefined)
      if (entity == key) out += c, known = true;
    if (!known && entity.size() > 1 && entity[0] == '#') {
      const bool hex = entity[1] == 'x';
      unsigned long code = 0;
      const char* first = entity.data() + (hex ? 2 : 1);
      const auto [end, error] =
          std::from_chars(first, entity.data() + entity.size(), code, hex ? 16 : 10);
      known = error == std::errc() && end == entity.data() + entity.size() && code > 0 &&
              code <= 0x10FFFF;
      if (known) out += utf8(code);
    }
    if (semicolon == std::string_view::npos || !known)
      throw Error("line " + std::to_string(line) + ": unknown entity \"&" + printable(entity, 20) +
                  (semicolon == std::string_view::npos ? "\"" : ";\""));
    i = semicolon;
  }
  return out;
}

bool XmlScanner::next(XmlEvent& event) {
  if (pendingEnd_) {
    pendingEnd_ = false;
    event = std::move(pending_);
    return true;
  }
  while (true) {
    const std::size_t lt = text_.find('<', pos_);
    if (lt == std::string_view::npos) {
      advance(text_.size() - pos_);
      if (!open_.empty())
        throw Error("line " + std::to_string(open_.back().second) + ": <" + open_.back().first +
                    "> is never closed");
      return false;
    }
    advance(lt - pos_);
    const std::string_view here = text_.substr(pos_);
    if (here.starts_with("<!--")) {
      skipPast("-->", "a comment");
    } else if (here.starts_with("<![CDATA[")) {
      skipPast("]]>", "a CDATA section");
    } else if (here.starts_with("<?")) {
      skipPast("?>", "a processing instruction");
    } else if (here.starts_with("<!")) {
      skipDoctype();
    } else if (here.starts_with("</")) {
      // An end tag: it must close the innermost open element.
      const int line = line_;
      advance(2);
      const std::string closed = name();
      while (pos_ < text_.size() && isSpace(text_[pos_])) advance(1);
      if (pos_ >= text_.size() || text_[pos_] != '>')
        fail("the end tag </" + closed + "> has no \">\"");
      advance(1);
      if (open_.empty())
        throw Error("line " + std::to_string(line) + ": </" + closed + "> closes no element");
      if (open_.back().first != closed)
        throw Error("line " + std::to_string(line) + ": </" + printable(closed, 40) + "> closes <" +
                    open_.back().first + "> (line " + std::to_string(open_.back().second) + ")");
      event = XmlEvent{XmlEvent::Kind::End, closed, {}, line, static_cast<int>(open_.size())};
      open_.pop_back();
      return true;
    } else {
      // A start tag: name, attributes, then ">" or "/>".
      const int line = line_;
      advance(1);
      XmlEvent start{XmlEvent::Kind::Start, name(), {}, line, static_cast<int>(open_.size()) + 1};
      if (start.name.empty()) fail("\"<\" begins no tag");
      while (true) {
        while (pos_ < text_.size() && isSpace(text_[pos_])) advance(1);
        if (pos_ >= text_.size())
          throw Error("line " + std::to_string(line) + ": the tag <" + start.name +
                      "> has no \">\"");
        if (text_[pos_] == '>' || text_.substr(pos_).starts_with("/>")) break;
        const int attributeLine = line_;
        const std::string key = name();
        while (pos_ < text_.size() && isSpace(text_[pos_])) advance(1);
        if (key.empty() || pos_ >= text_.size() || text_[pos_] != '=')
          fail("the attribute \"" + printable(key.empty() ? text_.substr(pos_, 1) : key, 40) +
               "\" of <" + start.name + "> has no \"=\"");
        advance(1);
        while (pos_ < text_.size() && isSpace(text_[pos_])) advance(1);
        const char quote = pos_ < text_.size() ? text_[pos_] : '\0';
        if (quote != '"' && quote != '\'')
          fail("the value of " + key + " in <" + start.name + "> must be in quotes");
        const std::size_t close = text_.find(quote, pos_ + 1);
        if (close == std::string_view::npos)
          throw Error("line " + std::to_string(attributeLine) + ": the value of " + key + " in <" +
                      start.name + "> never ends");
        start.attributes.emplace_back(
            key, decode(text_.substr(pos_ + 1, close - pos_ - 1), attributeLine));
        advance(close + 1 - pos_);
      }
      const bool selfClosing = text_[pos_] == '/';
      advance(selfClosing ? 2 : 1);
      if (start.depth > maxDepth_)
        throw Error("line " + std::to_string(line) + ": <" + start.name + "> lies " +
                    std::to_string(start.depth) + " elements deep, deeper than the " +
                    std::to_string(maxDepth_) + " TrajLab reads");
      if (selfClosing) {
        pending_ = XmlEvent{XmlEvent::Kind::End, start.name, {}, line, start.depth};
        pendingEnd_ = true;
      } else {
        open_.emplace_back(start.name, line);
      }
      event = std::move(start);
      return true;
    }
  }
}

}  // namespace trajlab
