include(GoogleTest)

# Every test carries its folder's name as a ctest label (`ctest -L '^(ui|stream)$'`: those areas;
# ./trajlab.sh stress runs the load-bearing ones under load).
# trajlab_gtest(NAME src...): a GoogleTest binary on trajlab_core, each test registered with ctest.
function(trajlab_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE trajlab_core GTest::gtest GTest::gtest_main trajlab_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  get_filename_component(area ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS ${area})
endfunction()

# One folder per area of the code.
add_subdirectory(foundation)
add_subdirectory(plan)
add_subdirectory(knots)
add_subdirectory(metrics)
add_subdirectory(stream)
add_subdirectory(output)
add_subdirectory(app)
add_subdirectory(cost)
add_subdirectory(link)
add_subdirectory(transport)
add_subdirectory(emulator)
add_subdirectory(host)
add_subdirectory(trust)
add_subdirectory(sim)
add_subdirectory(tune)
add_subdirectory(teach)
add_subdirectory(import)
add_subdirectory(ui)
add_subdirectory(board)
add_subdirectory(board_sim)
# Timings under the sanitizers mean nothing; the long runs are run in the normal tree.
if(NOT TRAJLAB_SANITIZE)
  add_subdirectory(bench)
  add_subdirectory(long)
endif()
