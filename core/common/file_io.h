#pragma once
// Whole-file reads and atomic writes: a failed write never leaves a half-written file behind.

#include <string>

namespace trajlab {

// Reads a whole file. Throws Error "cannot read FILE: reason".
std::string readFile(const std::string& file);

// Writes `text` to a temporary file in the same folder, flushes it, then renames it over `file`.
// Throws Error "cannot write FILE: reason"; the old file is then untouched.
void writeFileAtomically(const std::string& file, const std::string& text);

// The extension of a file name with its dot (".json"), or "" when there is none.
std::string fileExtension(const std::string& file);

}  // namespace trajlab
