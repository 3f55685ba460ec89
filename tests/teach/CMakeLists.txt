trajlab_gtest(teach_tests method_explanation_test.cpp explain_cli_test.cpp math_markup_test.cpp
              lookahead_timeline_test.cpp guided_tour_test.cpp)
target_link_libraries(teach_tests PRIVATE trajlab_cli nlohmann_json::nlohmann_json)
