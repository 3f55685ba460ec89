target_sources(trajlab_core PRIVATE drawing.cpp import_text.cpp import_format.cpp
                                    scenario_from_drawing.cpp)
# G-code and taught points.
target_sources(trajlab_core PRIVATE gcode_reader.cpp csv_points_reader.cpp)
# SVG.
target_sources(trajlab_core PRIVATE curve_flatten.cpp piece_budget.cpp svg_arc.cpp svg_numbers.cpp
                                    svg_outline.cpp svg_path_data.cpp svg_reader.cpp svg_shapes.cpp
                                    svg_transform.cpp xml_scanner.cpp)
# DXF: dxflib (Debian libdxflib-dev) reads it; linked privately, also in the fuzzing tree.
target_sources(trajlab_core PRIVATE dxf_chain.cpp dxf_groups.cpp dxf_reader.cpp)
find_path(DXFLIB_INCLUDE_DIR dxflib/dl_dxf.h REQUIRED)
find_library(DXFLIB_LIBRARY dxflib REQUIRED)
target_include_directories(trajlab_core SYSTEM PRIVATE ${DXFLIB_INCLUDE_DIR})
target_link_libraries(trajlab_core PRIVATE ${DXFLIB_LIBRARY})
