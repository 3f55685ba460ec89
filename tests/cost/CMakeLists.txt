trajlab_gtest(cost_tests cost_test.cpp same_results_test.cpp)
target_link_libraries(cost_tests PRIVATE trajlab_cli nlohmann_json::nlohmann_json)
