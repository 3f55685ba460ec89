trajlab_gtest(stream_tests stream_test.cpp)
