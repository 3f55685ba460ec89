trajlab_gtest(import_tests drawing_test.cpp compound_path_test.cpp)
