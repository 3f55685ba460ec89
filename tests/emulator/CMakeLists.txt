# The controller emulator and the host end to end: the state machine frame by frame, the real
# loops over an in-memory link, and trajlab-cli stream against the real trajlab-ctl-sim.
trajlab_gtest(emulator_tests controller_test.cpp emulator_options_test.cpp fault_injector_test.cpp
              stream_end_to_end_test.cpp cli_stream_test.cpp cli_peers_test.cpp
              hostile_host_test.cpp stream_driver_test.cpp)
target_link_libraries(emulator_tests PRIVATE trajlab_cli_core trajlab_transport Qt6::Core)
add_dependencies(emulator_tests trajlab-ctl-sim)
