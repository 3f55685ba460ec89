#pragma once
// JSON text read by TrajLab's rules, before any key means anything: bounded nesting (checked
// before the parser runs), no key twice in one object, every number within the range of a double.
// Messages say where (line and column, or the key path) and never quote more than a few dozen
// characters of the text. Core-internal: only .cpp files include it.

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>

#include "common/error.h"

namespace trajlab {

using Json = nlohmann::ordered_json;

class JsonError : public Error {
 public:
  enum class Kind {
    Syntax,  // not JSON at all (a --set value is then taken as a string)
    Rule,    // JSON, but nested too deep, a key twice, or a number beyond double range
  };
  JsonError(Kind kind, const std::string& message) : Error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// Parses `text`. Throws JsonError with messages such as
//   "not valid JSON: line 3, column 7: syntax error while parsing object key - unexpected '}'"
//   "robot.l1 = 1e400: the number is beyond the range of a double (±1.8e308)"
//   "path.type: the key appears twice in one object"
//   "nested deeper than 32 levels (line 1, column 33)".
Json parseStrictJson(std::string_view text);

// The JSON path of a key below `where` ("robot" + "l1" → "robot.l1"; "" + "name" → "name").
std::string jsonPath(const std::string& where, const std::string& key);

// A JSON value as a short message text (at most 60 characters).
std::string shownJson(const Json& value);

}  // namespace trajlab
