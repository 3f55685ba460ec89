# Long runs: not registered with ctest (half an hour each); ./trajlab.sh long-runs runs them.
add_executable(long_run_tests stream_long_run_test.cpp)
target_link_libraries(long_run_tests PRIVATE trajlab_core trajlab_cli Qt6::Core GTest::gtest
                      GTest::gtest_main trajlab_warnings)
target_include_directories(long_run_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(long_run_tests trajlab-ctl-sim)
