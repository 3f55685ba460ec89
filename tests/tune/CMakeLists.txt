trajlab_gtest(tune_tests metric_path_test.cpp sweep_test.cpp optimize_test.cpp tune_cli_test.cpp)
target_link_libraries(tune_tests PRIVATE trajlab_cli nlohmann_json::nlohmann_json)
