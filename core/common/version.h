#pragma once
// TrajLab's version, as the top CMakeLists.txt's project() gives it ("0.1.0"): what the exports'
// metadata headers name (io/export_meta.h).

namespace trajlab {

const char* trajlabVersion();

}  // namespace trajlab
