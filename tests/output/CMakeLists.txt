# Output files: atomic writes, streamed output, finite numbers, interrupts, what a writer's target
# and process can be.
trajlab_gtest(output_tests atomic_file_writer_test.cpp finite_output_test.cpp
              stream_output_test.cpp stream_interrupt_test.cpp comparison_markdown_test.cpp
              comparison_exports_test.cpp writers_test.cpp
              trajectory_exports_test.cpp)
target_link_libraries(output_tests PRIVATE trajlab_cli)
# The comparison's exports as they were (golden/), and where a mismatch leaves the new text.
target_compile_definitions(output_tests PRIVATE
                           TRAJLAB_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
                           TRAJLAB_ACTUAL_DIR="${CMAKE_CURRENT_BINARY_DIR}")
# The interrupt and writer tests run the real program in a child process.
add_dependencies(output_tests trajlab-cli)
