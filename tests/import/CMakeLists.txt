trajlab_gtest(import_tests drawing_test.cpp)
