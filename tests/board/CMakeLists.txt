# The board firmware's logic (core/board) on the host, driven with frames of TrajLab's own codec
# (core/link in trajlab_core): the interoperability check.
trajlab_gtest(board_tests board_harness.cpp crc_frame_test.cpp step_schedule_test.cpp
              motion_test.cpp controller_test.cpp)
target_link_libraries(board_tests PRIVATE trajlab_board)
