#include "scenario/strict_json.h"

#include <set>
#include <vector>

#include "common/limits.h"
#include "common/message_text.h"

namespace trajlab {

namespace {

std::string position(std::string_view text, std::size_t at) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// The nesting depth, counted over brackets outside strings, before the parser sees the text.
void checkDepth(std::string_view text) {
  int depth = 0;
  bool inString = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limits::kMaxJsonDepth)
        throw JsonError(JsonError::Kind::Rule, "nested deeper than " +
                                                   std::to_string(limits::kMaxJsonDepth) +
                                                   " levels (" + position(text, i) + ")");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

// Where the parser is: the chain of open objects (with their current key) and arrays (with the
// index of the element being read).
class PathTracker {
 public:
  std::string path() const {
    std::string text;
    for (const Frame& f : frames_) {
      if (f.isArray)
        text += "[" + std::to_string(f.index) + "]";
      else if (f.hasKey)
        text = jsonPath(text, f.key);
    }
    return text;
  }

  bool onEvent(Json::parse_event_t event, const Json& parsed) {
    using Event = Json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        frames_.emplace_back().isArray = event == Event::array_start;
        break;
      case Event::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        f.hasKey = true;
        if (!f.keys.insert(f.key).second)
          throw JsonError(JsonError::Kind::Rule,
                          printable(path(), 200) + ": the key appears twice in one object");
        break;
      }
      case Event::object_end:
      case Event::array_end:
        frames_.pop_back();
        elementDone();
        break;
      case Event::value:
        elementDone();
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool isArray = false;
    std::size_t index = 0;  // arrays: the element being read
    bool hasKey = false;    // objects: the key being read
    std::string key;
    std::set<std::string> keys;
  };
  void elementDone() {
    if (!frames_.empty() && frames_.back().isArray) ++frames_.back().index;
  }
  std::vector<Frame> frames_;
};

// nlohmann's message without its "[json.exception.parse_error.101] parse error at " prefix.
std::string plainMessage(const std::string& what) {
  std::string text = what;
  if (const std::size_t close = text.find("] ");
      text.rfind("[json.exception.", 0) == 0 && close != std::string::npos)
    text = text.substr(close + 2);
  if (text.rfind("parse error at ", 0) == 0) text = text.substr(15);
  return printable(text, 200);
}

}  // namespace

std::string jsonPath(const std::string& where, const std::string& key) {
  return where.empty() ? key : where + "." + key;
}

std::string shownJson(const Json& value) {
  // Large containers are shown by their size; everything else as written, cut short.
  constexpr std::size_t kShownElements = 8;
  if (value.is_array() && value.size() > kShownElements)
    return "an array of " + std::to_string(value.size());
  if (value.is_object() && value.size() > kShownElements)
    return "an object of " + std::to_string(value.size()) + " keys";
  return printable(value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), 60);
}

Json parseStrictJson(std::string_view text) {
  checkDepth(text);
  PathTracker tracker;
  try {
    return Json::parse(text, [&](int, Json::parse_event_t event, Json& parsed) {
      return tracker.onEvent(event, parsed);
    });
  } catch (const Json::out_of_range& e) {
    // The one out_of_range the parser raises: a number beyond double range (406).
    std::string what = e.what();
    const std::size_t open = what.find('\''), close = what.rfind('\'');
    const std::string number =
        open != std::string::npos && close > open ? what.substr(open + 1, close - open - 1) : "";
    const std::string where = tracker.path().empty() ? "the value" : tracker.path();
    throw JsonError(JsonError::Kind::Rule,
                    printable(where, 200) + " = " + printable(number, 40) +
                        ": the number is beyond the range of a double (±1.8e308)");
  } catch (const Json::exception& e) {
    throw JsonError(JsonError::Kind::Syntax, "not valid JSON: " + plainMessage(e.what()));
  }
}

}  // namespace trajlab
