cmake_minimum_required(VERSION 3.25)
project(TrajLab VERSION 0.1.0 LANGUAGES CXX)

# --- Language and output layout ---
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

# --- Dependencies: all from Debian 12 packages (trajlab.sh installs them) ---
# (The fuzzing tree needs only the core's: no Qt, no GoogleTest, no benchmark.)
option(TRAJLAB_FUZZ "Build only the core and the libFuzzer targets of tests/fuzz (clang)" OFF)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(mujoco 2.2.2 REQUIRED)
if(NOT TRAJLAB_FUZZ)
  find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Svg PrintSupport
               SerialPort Network Test)
  find_package(QCustomPlotQt6 REQUIRED)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
endif()

# --- Sanitizers: TRAJLAB_SANITIZE=ON builds everything here with AddressSanitizer and
# UndefinedBehaviorSanitizer, every report fatal (.ci/run's second tree: ./trajlab.sh test-sanitized).
# The 3D view's OpenGL tests and the benchmarks are left out of that tree (Mesa's software renderer
# is not ours to check, and timings under ASan mean nothing).
option(TRAJLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(TRAJLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # GCC's -Wmaybe-uninitialized sees false positives in libstdc++'s <regex> under ASan.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings for our own code only (imported targets are SYSTEM includes).
add_library(trajlab_warnings INTERFACE)
target_compile_options(trajlab_warnings INTERFACE -Wall -Wextra -Wpedantic)

# Where the built-in resources (scenarios, models) live.
set(TRAJLAB_RESOURCE_DIR ${PROJECT_SOURCE_DIR}/resources)

# --- Fuzzing: TRAJLAB_FUZZ=ON builds the core and the libFuzzer targets, nothing else
# (./trajlab.sh fuzz TARGET; tests/fuzz/fuzz_tree.cmake).
if(TRAJLAB_FUZZ)
  include(tests/fuzz/fuzz_tree.cmake)
  return()
endif()

add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(app)

enable_testing()
add_subdirectory(tests)
