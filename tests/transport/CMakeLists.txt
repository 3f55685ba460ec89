# fake_ctl_sim: a stand-in for trajlab-ctl-sim (it listens with Listener and echoes) for
# LocalEmulator's tests, chosen with TRAJLAB_CTL_SIM. Not named trajlab-ctl-sim: the real one is
# built into the same folder.
add_executable(fake_ctl_sim fake_ctl_sim.cpp)
target_link_libraries(fake_ctl_sim PRIVATE trajlab_transport trajlab_warnings)

# trajlab_transport_test(NAME src...): a GoogleTest binary on trajlab_transport (its own main).
function(trajlab_transport_test name)
  add_executable(${name} ${ARGN} qt_messages.cpp)
  target_link_libraries(${name} PRIVATE trajlab_transport Qt6::Core GTest::gtest trajlab_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  add_dependencies(${name} fake_ctl_sim)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS transport)
endfunction()

# transport_tests: with a QCoreApplication (never run), as a program that opens serial links has.
trajlab_transport_test(transport_tests transport_test_main.cpp link_address_test.cpp
                       tcp_link_test.cpp serial_link_test.cpp local_emulator_test.cpp)

# transport_no_app_tests: without any QCoreApplication, in the main thread, a std::thread and a
# QThread.
trajlab_transport_test(transport_no_app_tests no_app_test.cpp)
