#include "scenario/strict_json.h"

#include <nlohmann/json.hpp>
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

// nlohmann's message without its "[json.exception.parse_error.101] parse error at " prefix.
std::string plainMessage(const std::string& what) {
  std::string text = what;
  if (const std::size_t close = text.find("] ");
      text.rfind("[json.exception.", 0) == 0 && close != std::string::npos)
    text = text.substr(close + 2);
  if (text.rfind("parse error at ", 0) == 0) text = text.substr(15);
  return printable(text, 200);
}

// Builds the tree as the parser reads it, in time linear in the text: a key is appended to its
// object without nlohmann's search of the keys before it (ordered_json looks each key up in a
// list, which made 10⁵ keys in one object take seconds), duplicates are found in a set per open
// object. It knows where it is (the chain of open objects with their current key, and arrays with
// the index of the element being read) for the messages.
class TreeBuilder {
 public:
  explicit TreeBuilder(Json& root) : root_(root) {}

  std::string path() const {
    // In an array the element being read is the next one, or the last when it is an open
    // container itself.
    std::string text;
    for (const Frame& f : frames_) {
      if (f.node->is_array())
        text += "[" + std::to_string(f.node->size() - (&f == &frames_.back() ? 0 : 1)) + "]";
      else if (f.hasKey)
        text = jsonPath(text, f.key);
    }
    return text;
  }

  // nlohmann::json_sax's events.
  bool null() { return add(nullptr); }
  bool boolean(bool value) { return add(value); }
  bool number_integer(Json::number_integer_t value) { return add(value); }
  bool number_unsigned(Json::number_unsigned_t value) { return add(value); }
  bool number_float(Json::number_float_t value, const std::string&) { return add(value); }
  bool string(std::string& value) { return add(std::move(value)); }
  bool binary(Json::binary_t&) { return false; }  // JSON text has none
  bool start_object(std::size_t) { return open(Json::object()); }
  bool start_array(std::size_t) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(std::string& key) {
    Frame& f = frames_.back();
    f.key = key;
    f.hasKey = true;
    if (!f.keys.insert(key).second)
      throw JsonError(JsonError::Kind::Rule,
                      printable(path(), 200) + ": the key appears twice in one object");
    return true;
  }
  // A number beyond double range is nlohmann's error 406, its token the number as written.
  bool parse_error(std::size_t, const std::string& token, const nlohmann::detail::exception& e) {
    if (e.id == 406) {
      const std::string where = path().empty() ? "the value" : path();
      throw JsonError(JsonError::Kind::Rule,
                      printable(where, 200) + " = " + printable(token, 40) +
                          ": the number is beyond the range of a double (±1.8e308)");
    }
    throw JsonError(JsonError::Kind::Syntax, "not valid JSON: " + plainMessage(e.what()));
  }

 private:
  struct Frame {
    Json* node;           // the open object or array
    bool hasKey = false;  // objects: the key being read
    std::string key;
    std::set<std::string> keys;
  };

  // Places a value where the parser is (the root, the end of an array, under an object's key)
  // and returns it.
  Json& place(Json&& value) {
    if (frames_.empty()) return root_ = std::move(value);
    Json& parent = *frames_.back().node;
    if (parent.is_array()) return parent.get_ref<Json::array_t&>().emplace_back(std::move(value));
    // The key is new (checked in key()): appended, not searched for.
    return parent.get_ref<Json::object_t&>()
        .emplace_back(frames_.back().key, std::move(value))
        .second;
  }
  bool add(Json&& value) {
    place(std::move(value));
    return true;
  }
  bool open(Json&& container) {
    frames_.push_back({&place(std::move(container)), false, {}, {}});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }

  Json& root_;
  std::vector<Frame> frames_;
};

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
  Json root;
  TreeBuilder builder(root);
  Json::sax_parse(text, &builder);
  return root;
}

}  // namespace trajlab
