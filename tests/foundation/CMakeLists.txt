trajlab_gtest(foundation_tests scara_test.cpp path_test.cpp knots_test.cpp scenario_test.cpp
              memory_policy_test.cpp)
trajlab_gtest(cli_tests cli_test.cpp)
target_link_libraries(cli_tests PRIVATE trajlab_cli)
