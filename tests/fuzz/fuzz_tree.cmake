# The fuzzing tree (TRAJLAB_FUZZ=ON, included by the top-level CMakeLists.txt): the core libraries
# (trajlab_core, trajlab_sim) built with libFuzzer's coverage, AddressSanitizer and
# UndefinedBehaviorSanitizer (every report fatal), and the libFuzzer targets of tests/fuzz. No UI,
# no transports, no tests, no benchmarks: ./trajlab.sh fuzz TARGET configures and runs it.

# --- Clang only: libFuzzer is part of clang (libclang-rt-14-dev) ---
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TRAJLAB_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                      "configure with CC=clang CXX=clang++ (./trajlab.sh fuzz does)")
endif()
if(TRAJLAB_SANITIZE)
  message(FATAL_ERROR "TRAJLAB_FUZZ and TRAJLAB_SANITIZE exclude each other (the fuzzing tree "
                      "has the sanitizers already)")
endif()

# --- Instrumentation: every core object; the targets link libFuzzer itself ---
set(TRAJLAB_FUZZ_SANITIZERS address,undefined)
add_compile_options(-fsanitize=fuzzer-no-link,${TRAJLAB_FUZZ_SANITIZERS} -fno-sanitize-recover=all
                    -fno-omit-frame-pointer)
add_link_options(-fsanitize=${TRAJLAB_FUZZ_SANITIZERS})

add_subdirectory(core)
add_subdirectory(tests/fuzz)

# --- Hot loops without libFuzzer's coverage (still with both sanitizers): their branches say
# nothing about the input, and the coverage callbacks in them cost much of an execution ---
# The frame CRC: eight bit steps per byte of every frame read or written (a fifth of a link
# target's time).
set_source_files_properties(
  ${PROJECT_SOURCE_DIR}/core/link/crc16.cpp DIRECTORY ${PROJECT_SOURCE_DIR}/core
  PROPERTIES COMPILE_OPTIONS "-fno-sanitize-coverage=inline-8bit-counters,trace-cmp,pc-table,indirect-calls")
