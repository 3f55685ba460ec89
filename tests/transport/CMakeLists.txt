# trajlab_transport_test(NAME src...): a GoogleTest binary on trajlab_transport (its own main).
function(trajlab_transport_test name)
  add_executable(${name} ${ARGN} qt_messages.cpp)
  target_link_libraries(${name} PRIVATE trajlab_transport Qt6::Core GTest::gtest trajlab_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endfunction()

# transport_tests: with a QCoreApplication (never run), as a program that opens serial links has.
trajlab_transport_test(transport_tests transport_test_main.cpp link_address_test.cpp
                       tcp_link_test.cpp serial_link_test.cpp)
