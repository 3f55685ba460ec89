target_sources(trajlab_core PRIVATE drawing.cpp import_text.cpp gcode_reader.cpp csv_points_reader.cpp
                                    import_format.cpp scenario_from_drawing.cpp)
