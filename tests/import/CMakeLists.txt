trajlab_gtest(import_tests drawing_test.cpp compound_path_test.cpp gcode_reader_test.cpp
              csv_points_reader_test.cpp scenario_from_drawing_test.cpp taught_times_test.cpp
              svg_reader_test.cpp dxf_reader_test.cpp import_formats_test.cpp)
