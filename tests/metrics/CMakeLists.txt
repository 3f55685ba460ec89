trajlab_gtest(metrics_tests poly_extremes_test.cpp metrics_test.cpp pipeline_test.cpp)
