# The simulated board (core/board_sim, trajlab-avr-sim), built when simavr is found: the step
# audit, the program on a tiny test firmware of its own (built with avr-gcc), and TrajLab's
# firmware streamed to end to end. `ctest -L board` runs these and tests/board.
if(NOT TARGET trajlab_board_sim)
  return()
endif()
find_program(TRAJLAB_AVR_GCC avr-gcc)
if(NOT TRAJLAB_AVR_GCC)
  message(STATUS "avr-gcc not found: no board_sim tests")
  return()
endif()

# The test firmware: echo and a few steps (not TrajLab's firmware), beside the programs (bin/).
set(pin_firmware ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/board_sim_pin_test.elf)
add_custom_command(OUTPUT ${pin_firmware}
  COMMAND ${TRAJLAB_AVR_GCC} -mmcu=atmega2560 -DF_CPU=16000000UL -Os -std=gnu99 -Wall -Werror
          -o ${pin_firmware} ${CMAKE_CURRENT_SOURCE_DIR}/pin_test_firmware.c
  DEPENDS pin_test_firmware.c
  COMMENT "avr-gcc board_sim_pin_test.elf")
add_custom_target(board_sim_pin_firmware DEPENDS ${pin_firmware})

trajlab_gtest(board_sim_tests step_audit_test.cpp avr_sim_program_test.cpp)
target_link_libraries(board_sim_tests PRIVATE trajlab_board_sim Qt6::Core nlohmann_json::nlohmann_json)
add_dependencies(board_sim_tests trajlab-avr-sim board_sim_pin_firmware)

# TrajLab's firmware on the simulated board, end to end (the firmware's elf from app/firmware):
# streams in real time, the longest a minute, so a longer timeout than trajlab_gtest's.
if(NOT TARGET trajlab-firmware)
  return()
endif()
add_executable(board_stream_tests board_stream_test.cpp board_host_test.cpp)
target_link_libraries(board_stream_tests PRIVATE trajlab_core trajlab_cli_core trajlab_transport
                      Qt6::Core nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main
                      trajlab_warnings)
target_include_directories(board_stream_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(board_stream_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 400 LABELS board_sim)
add_dependencies(board_stream_tests trajlab-avr-sim trajlab-firmware trajlab-cli)
