#pragma once
// The built-in examples (resources/scenarios, File ▸ Open example): part of the program, not the
// user's files. They open read-only (Save asks where to save a copy), and their folder is never
// remembered or offered for the user's files.

#include <QString>

namespace trajlab {

// The examples' folder [absolute path].
QString examplesDir();
// Whether `path` (a file or a folder) is in the examples' folder (compared as canonical paths).
bool isInExamples(const QString& path);

}  // namespace trajlab
