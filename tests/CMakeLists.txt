include(GoogleTest)

# trajlab_gtest(NAME src...): a GoogleTest binary on trajlab_core, each test registered with ctest.
function(trajlab_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE trajlab_core GTest::gtest GTest::gtest_main trajlab_warnings)
  target_compile_definitions(${name} PRIVATE TRAJLAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endfunction()

# One folder per area of the code.
add_subdirectory(foundation)
add_subdirectory(plan)
add_subdirectory(metrics)
add_subdirectory(stream)
add_subdirectory(output)
add_subdirectory(app)
add_subdirectory(cost)
add_subdirectory(link)
add_subdirectory(trust)
add_subdirectory(sim)
add_subdirectory(bench)
add_subdirectory(ui)
