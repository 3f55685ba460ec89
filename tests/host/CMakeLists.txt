trajlab_gtest(host_tests tick_stream_test.cpp)
