# The option parser trajlab-cli and the window share (one set of rules for both).
add_library(trajlab_args STATIC cli/args.cpp)
target_include_directories(trajlab_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trajlab_args PUBLIC trajlab_core PRIVATE trajlab_warnings)

# The command line, as two libraries (so tests can call it) and a thin main. Two, so that the
# core-side test programs (cost, emulator) link neither Qt Widgets nor MuJoCo:
# - trajlab_cli_core: the dispatcher (cli::runCommands) and every command that needs only
#   trajlab_core and trajlab_transport (cli::coreCommands: all but sweep and simulate);
# - trajlab_cli: adds sweep, whose --plot draws with the window's sweep plot (trajlab_ui, a
#   QApplication only then), and simulate (trajlab_sim, MuJoCo); cli::commands and cli::run are
#   the whole trajlab-cli.
add_library(trajlab_cli_core STATIC
  cli/cli.cpp cli/cmd_knots.cpp cli/cmd_validate.cpp cli/cmd_plan.cpp cli/cmd_compare.cpp
  cli/cmd_cost.cpp cli/cmd_stream.cpp cli/method_list.cpp cli/cmd_optimize.cpp cli/cmd_explain.cpp
  cli/cmd_import.cpp)
target_include_directories(trajlab_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trajlab_cli_core PUBLIC trajlab_args trajlab_core trajlab_transport
                      PRIVATE Qt6::Core nlohmann_json::nlohmann_json trajlab_warnings)

add_library(trajlab_cli STATIC cli/all_commands.cpp cli/cmd_sweep.cpp cli/cmd_simulate.cpp)
target_link_libraries(trajlab_cli PUBLIC trajlab_cli_core trajlab_sim
                      PRIVATE trajlab_ui Qt6::Core Qt6::Widgets nlohmann_json::nlohmann_json trajlab_warnings)

add_executable(trajlab-cli cli_main.cpp)
target_link_libraries(trajlab-cli PRIVATE trajlab_cli trajlab_warnings)

# The GUI: a thin main over the widgets library.
add_executable(trajlab trajlab_main.cpp last_resort_application.cpp window_options.cpp)
target_link_libraries(trajlab PRIVATE trajlab_ui trajlab_args trajlab_warnings)

# The controller emulator: a thin main over the emulator core and the transports.
add_executable(trajlab-ctl-sim ctl_sim_main.cpp)
target_link_libraries(trajlab-ctl-sim PRIVATE trajlab_core trajlab_sim trajlab_transport trajlab_warnings)

# The board firmware (avr-g++, when found).
add_subdirectory(firmware)

# The simulated board (simavr): built when core/board_sim found simavr.
if(TARGET trajlab_board_sim)
  add_executable(trajlab-avr-sim avr_sim_main.cpp)
  target_link_libraries(trajlab-avr-sim PRIVATE trajlab_board_sim trajlab_warnings)
endif()
