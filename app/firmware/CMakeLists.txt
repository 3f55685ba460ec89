# The firmware for an Arduino Mega 2560 + RAMPS 1.4, built with avr-g++ when it is found
# (Debian's gcc-avr, avr-libc): build/bin/firmware/trajlab-mega2560.elf and .hex, its flash and
# RAM use printed by avr-size. Without avr-g++ the rest of the build goes on without it.
find_program(TRAJLAB_AVR_CXX avr-g++)
find_program(TRAJLAB_AVR_OBJCOPY avr-objcopy)
find_program(TRAJLAB_AVR_SIZE avr-size)
if(NOT TRAJLAB_AVR_CXX OR NOT TRAJLAB_AVR_OBJCOPY OR NOT TRAJLAB_AVR_SIZE)
  message(STATUS "avr-g++ not found: the board firmware is not built")
  return()
endif()

set(out ${CMAKE_BINARY_DIR}/bin/firmware)
get_property(board_sources GLOBAL PROPERTY TRAJLAB_BOARD_SOURCES)
get_property(board_definitions GLOBAL PROPERTY TRAJLAB_BOARD_DEFINITIONS)
set(sources ${board_sources} ${CMAKE_CURRENT_SOURCE_DIR}/firmware_main.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/serial_port.cpp ${CMAKE_CURRENT_SOURCE_DIR}/step_timer.cpp)

# trajlab_firmware(NAME DEFINITIONS...): bin/firmware/NAME.elf and .hex with the board's build
# options DEFINITIONS; one object per source (its header dependencies in a depfile), then the link.
function(trajlab_firmware name)
  set(definitions ${ARGN})
  list(TRANSFORM definitions PREPEND -D)
  set(flags -mmcu=atmega2560 -DF_CPU=16000000UL -std=c++14 -O2 -Wall -Wextra -fno-exceptions
            -fno-rtti -fno-threadsafe-statics -ffunction-sections -fdata-sections
            -I${PROJECT_SOURCE_DIR}/core -I${CMAKE_CURRENT_SOURCE_DIR} ${definitions})
  set(objects)
  foreach(source ${sources})
    get_filename_component(stem ${source} NAME_WE)
    set(object ${CMAKE_CURRENT_BINARY_DIR}/${name}/${stem}.o)
    add_custom_command(
      OUTPUT ${object}
      COMMAND ${TRAJLAB_AVR_CXX} ${flags} -MD -MF ${object}.d -c ${source} -o ${object}
      DEPENDS ${source}
      DEPFILE ${object}.d
      COMMENT "avr-g++ ${name}: ${stem}.cpp"
      VERBATIM)
    list(APPEND objects ${object})
  endforeach()
  set(elf ${out}/${name}.elf)
  set(hex ${out}/${name}.hex)
  add_custom_command(
    OUTPUT ${elf} ${hex}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out}
    COMMAND ${TRAJLAB_AVR_CXX} -mmcu=atmega2560 -O2 -Wl,--gc-sections ${objects} -o ${elf}
    COMMAND ${TRAJLAB_AVR_OBJCOPY} -O ihex -R .eeprom ${elf} ${hex}
    COMMAND ${TRAJLAB_AVR_SIZE} -C --mcu=atmega2560 ${elf}
    DEPENDS ${objects}
    COMMENT "Linking the board firmware bin/firmware/${name}.elf and .hex"
    VERBATIM)
  add_custom_target(${name} ALL DEPENDS ${elf} ${hex})
endfunction()

# The firmware (./trajlab.sh flash), and for the step-rate benchmark the same firmware announcing
# the step generator's whole rate (127 000 pulses/s per axis, beyond what holds with the link at
# line rate): simavr only, never a real board.
trajlab_firmware(trajlab-mega2560 ${board_definitions})
list(FILTER board_definitions EXCLUDE REGEX "^TRAJLAB_BOARD_MAX_RATE=")
trajlab_firmware(trajlab-mega2560-bench ${board_definitions} TRAJLAB_BOARD_MAX_RATE=127000)
add_custom_target(trajlab-firmware ALL)
add_dependencies(trajlab-firmware trajlab-mega2560 trajlab-mega2560-bench)
