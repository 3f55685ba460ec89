# trajlab_board: the firmware's logic (freestanding C++14: no standard library, no heap), built
# for the host here (tests/board, core/board_sim read its constants) and for the AVR by
# app/firmware. The build options are the board's (board_pins.h, board_limits.h); both builds
# get the same definitions (the global property TRAJLAB_BOARD_DEFINITIONS).
set(TRAJLAB_BOARD_DRIVER "drv8825" CACHE STRING "Step driver timing preset: a4988, drv8825, tmc2209")
set_property(CACHE TRAJLAB_BOARD_DRIVER PROPERTY STRINGS a4988 drv8825 tmc2209)
set(TRAJLAB_BOARD_STEPS_PER_TURN 16000 CACHE STRING
    "Steps per joint turn: full steps x microsteps x gear (pulses_per_rad = this / 2 pi)")
set(TRAJLAB_BOARD_MAX_RATE 50000 CACHE STRING "Pulses/s per axis the board announces")
set(TRAJLAB_BOARD_MAX_ACCEL 2000000 CACHE STRING "Pulses/s^2 per axis the board announces")
if(NOT TRAJLAB_BOARD_DRIVER MATCHES "^(a4988|drv8825|tmc2209)$")
  message(FATAL_ERROR "TRAJLAB_BOARD_DRIVER = ${TRAJLAB_BOARD_DRIVER}: must be a4988, drv8825 or tmc2209")
endif()
string(TOUPPER ${TRAJLAB_BOARD_DRIVER} driver)
set_property(GLOBAL PROPERTY TRAJLAB_BOARD_DEFINITIONS
             TRAJLAB_BOARD_DRIVER=TRAJLAB_DRIVER_${driver}
             TRAJLAB_BOARD_STEPS_PER_TURN=${TRAJLAB_BOARD_STEPS_PER_TURN}
             TRAJLAB_BOARD_MAX_RATE=${TRAJLAB_BOARD_MAX_RATE}
             TRAJLAB_BOARD_MAX_ACCEL=${TRAJLAB_BOARD_MAX_ACCEL})
get_property(definitions GLOBAL PROPERTY TRAJLAB_BOARD_DEFINITIONS)

set(TRAJLAB_BOARD_SOURCES frame_receiver.cpp board_messages.cpp motion.cpp controller.cpp)
list(TRANSFORM TRAJLAB_BOARD_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set_property(GLOBAL PROPERTY TRAJLAB_BOARD_SOURCES ${TRAJLAB_BOARD_SOURCES})

add_library(trajlab_board STATIC ${TRAJLAB_BOARD_SOURCES})
target_include_directories(trajlab_board PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_compile_definitions(trajlab_board PUBLIC ${definitions})
set_target_properties(trajlab_board PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS OFF)
target_compile_options(trajlab_board PRIVATE -fno-exceptions -fno-rtti)
target_link_libraries(trajlab_board PRIVATE trajlab_warnings)
