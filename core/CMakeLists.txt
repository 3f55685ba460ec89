# trajlab_core: everything that computes. C++ and Eigen only, no Qt.
add_library(trajlab_core STATIC)
target_include_directories(trajlab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trajlab_core
  PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json trajlab_warnings)

# One folder per concept; each adds its own sources.
add_subdirectory(common)
add_subdirectory(robot)
add_subdirectory(path)
add_subdirectory(joint_path)
add_subdirectory(knots)
add_subdirectory(scenario)
add_subdirectory(plan)
add_subdirectory(eval)
add_subdirectory(metrics)
add_subdirectory(pipeline)
add_subdirectory(io)
add_subdirectory(cost)
add_subdirectory(link)
add_subdirectory(emulator)
add_subdirectory(host)
add_subdirectory(tune)
add_subdirectory(teach)
add_subdirectory(import)

# trajlab_board (freestanding C++14, the firmware's logic) is a library of its own.
add_subdirectory(board)

# trajlab_transport (Qt Network, Qt SerialPort, POSIX pty) carries the link's bytes: the only core
# part that links Qt (not in the fuzzing tree, which has no Qt).
if(NOT TRAJLAB_FUZZ)
  add_subdirectory(transport)
endif()

# trajlab_sim (MuJoCo) is a library of its own on top of trajlab_core.
add_subdirectory(sim)

# trajlab_board_sim (simavr) is a library of its own on top of trajlab_core, when simavr is found.
add_subdirectory(board_sim)
