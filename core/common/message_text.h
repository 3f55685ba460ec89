#pragma once
// User text inside messages: whatever a file or a command line holds (invalid UTF-8, control
// bytes, megabytes) is shown short, printable and cut only at character boundaries.

#include <string>
#include <string_view>

namespace trajlab {

// `text` made safe to print: valid UTF-8 characters are kept, every other byte and every control
// character is shown as \xHH, and when more than `maxChars` characters would be shown the text is
// cut at a character boundary and ends with "…".
std::string printable(std::string_view text, std::size_t maxChars = 60);

// Length in bytes of the valid UTF-8 character at text[i], or 0 when the bytes there are not one.
std::size_t utf8CharacterLength(std::string_view text, std::size_t i);

// Whether `text` is valid UTF-8 (no overlong forms, no surrogates, nothing past U+10FFFF).
bool isValidUtf8(std::string_view text);

}  // namespace trajlab
