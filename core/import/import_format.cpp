#include "import/import_format.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <sstream>

#include "common/error.h"
#include "common/file_io.h"
#include "common/message_text.h"
#include "import/csv_points_reader.h"
#include "import/dxf_reader.h"
#include "import/gcode_reader.h"
#include "import/svg_reader.h"

namespace trajlab {

namespace {

// Every format, one line each: name, extensions, summary, reader.
constexpr std::array kImportFormats{
    ImportFormat{"gcode", ".ngc .nc .gcode .tap",
                 "G-code (LinuxCNC/RS-274: G0-G3, G20/G21, G90/G91)", readGcode},
    ImportFormat{"svg", ".svg", "SVG drawing (paths and basic shapes)", readSvg},
    ImportFormat{"dxf", ".dxf", "DXF drawing (LINE, ARC, CIRCLE, LWPOLYLINE, POLYLINE)", readDxf},
    ImportFormat{"csv", ".csv", "CSV of taught points (x, y[, t])", readCsvPoints},
};

// The extensions of a format, one by one.
std::vector<std::string> extensionsOf(const ImportFormat& format) {
  std::istringstream in(format.extensions);
  std::vector<std::string> list;
  for (std::string extension; in >> extension;) list.push_back(extension);
  return list;
}

std::string lowered(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

std::span<const ImportFormat> importFormats() {
  return kImportFormats;
}

const ImportFormat& importFormatNamed(const std::string& name) {
  for (const ImportFormat& format : kImportFormats)
    if (name == format.name) return format;
  std::string names;
  for (const ImportFormat& format : kImportFormats)
    names += (names.empty() ? "" : ", ") + std::string(format.name);
  throw Error("--format " + printable(name) + ": the formats are " + names);
}

const ImportFormat* importFormatOf(const std::string& file) {
  const std::string extension = lowered(fileExtension(file));
  for (const ImportFormat& format : kImportFormats) {
    const auto list = extensionsOf(format);
    if (!extension.empty() && std::find(list.begin(), list.end(), extension) != list.end())
      return &format;
  }
  return nullptr;
}

const ImportFormat& requireImportFormatOf(const std::string& file) {
  if (const ImportFormat* format = importFormatOf(file)) return *format;
  std::string known;
  for (const ImportFormat& format : kImportFormats)
    known += (known.empty() ? "" : "; ") + std::string(format.name) + ": " + format.extensions;
  const std::string extension = fileExtension(file);
  throw Error(printable(file, 200) + ": " +
              (extension.empty() ? std::string("no extension")
                                 : "the extension \"" + printable(extension) + "\"") +
              " is no import format's (" + known + "): give --format");
}

std::string importDialogFilter() {
  std::string all, each;
  for (const ImportFormat& format : kImportFormats) {
    std::string patterns;
    for (const std::string& extension : extensionsOf(format))
      patterns += (patterns.empty() ? "*" : " *") + extension;
    all += (all.empty() ? "" : " ") + patterns;
    each += ";;" + std::string(format.summary) + " (" + patterns + ")";
  }
  return "Drawings (" + all + ")" + each + ";;All files (*)";
}

}  // namespace trajlab
