# The libFuzzer targets (TRAJLAB_FUZZ=ON only; ./trajlab.sh fuzz TARGET runs one). Each is one
# file, TARGET_fuzz.cpp, on the core function the CLI, the window or the emulator calls.
set(TRAJLAB_FUZZ_TARGETS scenario tick_file mjcf host_link emulator_link)
foreach(target ${TRAJLAB_FUZZ_TARGETS})
  add_executable(fuzz_${target} ${target}_fuzz.cpp)
  target_link_libraries(fuzz_${target} PRIVATE trajlab_sim trajlab_warnings)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The seeds recorded from real sessions (tests/fuzz/seeds; run again when the protocol changes):
#   build-fuzz/bin/record_seeds tests/fuzz/seeds
add_executable(record_seeds record_seeds.cpp)
target_link_libraries(record_seeds PRIVATE trajlab_sim trajlab_warnings)
target_include_directories(record_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests)
