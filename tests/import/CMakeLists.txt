trajlab_gtest(import_tests drawing_test.cpp svg_reader_test.cpp dxf_reader_test.cpp)
