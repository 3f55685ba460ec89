# The option parser trajlab-cli and the window share (one set of rules for both).
add_library(trajlab_args STATIC cli/args.cpp)
target_include_directories(trajlab_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trajlab_args PUBLIC trajlab_core PRIVATE trajlab_warnings)

# The command line: a library (so tests can call it) and a thin main.
add_library(trajlab_cli STATIC
  cli/cli.cpp cli/cmd_knots.cpp cli/cmd_validate.cpp
  cli/cmd_plan.cpp cli/cmd_compare.cpp cli/cmd_simulate.cpp cli/cmd_cost.cpp cli/cmd_stream.cpp
  cli/method_list.cpp cli/cmd_sweep.cpp cli/cmd_optimize.cpp cli/cmd_explain.cpp)
target_include_directories(trajlab_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# trajlab_ui: `sweep --plot` draws with the window's sweep plot (a QApplication only then).
target_link_libraries(trajlab_cli PUBLIC trajlab_args trajlab_core trajlab_sim trajlab_transport
                      PRIVATE trajlab_ui Qt6::Core Qt6::Widgets nlohmann_json::nlohmann_json trajlab_warnings)

add_executable(trajlab-cli cli_main.cpp)
target_link_libraries(trajlab-cli PRIVATE trajlab_cli trajlab_warnings)

# The GUI: a thin main over the widgets library.
add_executable(trajlab trajlab_main.cpp last_resort_application.cpp window_options.cpp)
target_link_libraries(trajlab PRIVATE trajlab_ui trajlab_args trajlab_warnings)

# The controller emulator: a thin main over the emulator core and the transports.
add_executable(trajlab-ctl-sim ctl_sim_main.cpp)
target_link_libraries(trajlab-ctl-sim PRIVATE trajlab_core trajlab_sim trajlab_transport trajlab_warnings)
