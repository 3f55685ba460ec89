target_sources(trajlab_core PRIVATE drawing.cpp)
target_sources(trajlab_core PRIVATE curve_flatten.cpp piece_budget.cpp svg_arc.cpp svg_numbers.cpp
                                    svg_outline.cpp svg_path_data.cpp svg_reader.cpp svg_shapes.cpp
                                    svg_transform.cpp xml_scanner.cpp)
