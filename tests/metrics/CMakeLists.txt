trajlab_gtest(metrics_tests poly_extremes_test.cpp metrics_test.cpp pipeline_test.cpp compare_cancel_test.cpp online_metrics_test.cpp
              metric_columns_test.cpp rate_limits_test.cpp)
