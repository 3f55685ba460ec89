# trajlab_board_sim: the Mega 2560 board on simavr (libsimavr, found by pkg-config), for
# trajlab-avr-sim, the board tests and the benchmark. No Qt. Left out when simavr is missing
# (then `if(TARGET trajlab_board_sim)` is false for the program and the tests).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(SIMAVR QUIET IMPORTED_TARGET simavr)
endif()
if(NOT SIMAVR_FOUND)
  message(STATUS "simavr not found (libsimavr-dev, libelf-dev): no trajlab-avr-sim, no board tests")
  return()
endif()

add_library(trajlab_board_sim STATIC
  avr_board.cpp
  compare_guard.cpp
  uart_bridge.cpp
  step_audit.cpp
  isr_meter.cpp
  link_tap.cpp
  wall_pacer.cpp
  board_report.cpp
  board_sim.cpp
  avr_sim_command.cpp)
target_include_directories(trajlab_board_sim PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(trajlab_board_sim
  PUBLIC trajlab_core
  PRIVATE PkgConfig::SIMAVR util nlohmann_json::nlohmann_json trajlab_warnings)
