# trajlab-bench: Google Benchmark suite (./trajlab.sh bench); not a ctest test.
add_executable(trajlab-bench bench_main.cpp compare_growth.cpp compare_scenario.cpp)
target_link_libraries(trajlab-bench PRIVATE trajlab_core trajlab_sim benchmark::benchmark trajlab_warnings)
target_include_directories(trajlab-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# The firmware's step generator in simavr (when simavr and the firmware are built).
if(TARGET trajlab_board_sim AND TARGET trajlab-firmware)
  target_sources(trajlab-bench PRIVATE board_step_rate.cpp)
  target_link_libraries(trajlab-bench PRIVATE trajlab_board_sim trajlab_cli_core Qt6::Core
                        nlohmann_json::nlohmann_json)
  add_dependencies(trajlab-bench trajlab-firmware)
endif()
