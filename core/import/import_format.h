#pragma once
// The one list of drawing formats TrajLab imports: a name, the file extensions, a one-line
// summary and the reader of each. The CLI's --format, its help, the window's file dialog filter
// and its drag-and-drop all read it (the list itself: kImportFormats in import_format.cpp, one
// line per format, in the manner of MuJoCo's mjxmacro lists).

#include <span>
#include <string>

#include "import/drawing.h"

namespace trajlab {

struct ImportFormat {
  const char* name;        // as --format takes it: "gcode"
  const char* extensions;  // lower case, with their dots, space-separated: ".ngc .nc .gcode"
  const char* summary;     // one line: "G-code (LinuxCNC/RS-274 subset)"
  Drawing (*read)(const std::string& file, const ImportOptions& options);
};

std::span<const ImportFormat> importFormats();

// The format named `name`; throws Error "--format NAME: the formats are gcode, svg, dxf, csv".
const ImportFormat& importFormatNamed(const std::string& name);
// The format whose extension FILE has (any case), or nullptr.
const ImportFormat* importFormatOf(const std::string& file);
// The same, throwing Error "FILE: the extension ".x" is no import format's (gcode: .ngc …;
// csv: .csv): give --format" when none has it.
const ImportFormat& requireImportFormatOf(const std::string& file);

// A file dialog's filter: "Drawings (*.ngc … *.csv);;G-code … (*.ngc …);;…;;All files (*)".
std::string importDialogFilter();

}  // namespace trajlab
