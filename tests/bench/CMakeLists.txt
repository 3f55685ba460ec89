# trajlab-bench: Google Benchmark suite (./trajlab.sh bench); not a ctest test.
add_executable(trajlab-bench bench_main.cpp compare_growth.cpp compare_scenario.cpp)
target_link_libraries(trajlab-bench PRIVATE trajlab_core trajlab_sim benchmark::benchmark trajlab_warnings)
target_include_directories(trajlab-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
