# Qt's test library without the definitions it adds to every file (QT_TESTCASE_BUILDDIR and
# _SOURCEDIR, absolute paths for QFINDTESTDATA, which these tests do not use), so that the files
# compile the same in any checkout (a compiler cache serves every clone).
add_library(trajlab_qt_test INTERFACE)
target_link_libraries(trajlab_qt_test INTERFACE $<LINK_ONLY:Qt6::Test>)
target_include_directories(trajlab_qt_test INTERFACE
  $<TARGET_PROPERTY:Qt6::Test,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(trajlab_qt_test INTERFACE QT_TESTLIB_LIB)

# The window tests' fixture (window_fixture.h), compiled once for every program that drives a window.
add_library(trajlab_window_fixture STATIC window_fixture.cpp)
target_link_libraries(trajlab_window_fixture PUBLIC trajlab_ui trajlab_qt_test GTest::gtest
                      PRIVATE QCustomPlotQt6::QCustomPlotQt6 trajlab_warnings)
target_include_directories(trajlab_window_fixture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/tests)

# GUI tests: widgets driven by QTest events on the offscreen platform (no display needed).
# The recovery tests run the real `trajlab` (built first) and kill it.
# The Controller dock's tests run the real controller emulator (trajlab-ctl-sim), built first and
# found beside the test (support/built_program.h); the tests set TRAJLAB_CTL_SIM to it.
add_executable(ui_tests ui_test_main.cpp window_test.cpp trust_test.cpp display_units_test.cpp
               controller_test.cpp explain_test.cpp
               deviation_panel_test.cpp sweep_test.cpp lookahead_test.cpp tour_test.cpp
               comparison_test.cpp comparison_model_test.cpp recovery_test.cpp workspaces_test.cpp
               polyline_simplify_test.cpp idle_memory_return_test.cpp image_writers_test.cpp
               math_html_test.cpp window_defects_test.cpp points_test.cpp import_test.cpp
               rate_limits_window_test.cpp)
target_link_libraries(ui_tests PRIVATE trajlab_window_fixture trajlab_ui trajlab_cli QCustomPlotQt6::QCustomPlotQt6 trajlab_qt_test GTest::gtest
                      nlohmann_json::nlohmann_json trajlab_warnings)
target_include_directories(ui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(ui_tests trajlab-ctl-sim trajlab)
gtest_discover_tests(ui_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120 LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# `trajlab --screenshot` writes a non-empty PNG.
add_test(NAME ui.screenshot
  COMMAND ${CMAKE_COMMAND} -DTRAJLAB=$<TARGET_FILE:trajlab> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/screenshot.png
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_screenshot.cmake)
set_tests_properties(ui.screenshot PROPERTIES LABELS ui TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# `trajlab --screenshot OUT --view V` with V's dock raised (tour: the tour started) writes a PNG.
foreach(view sweep explain tour)
  add_test(NAME ui.screenshot_${view}
    COMMAND ${CMAKE_COMMAND} -DTRAJLAB=$<TARGET_FILE:trajlab>
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/screenshot-${view}.png "-DARGS=--view;${view}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_screenshot.cmake)
  set_tests_properties(ui.screenshot_${view} PROPERTIES LABELS ui
    TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endforeach()

# Regression: `trajlab --screenshot` with a bad file used to wait forever on an error dialog; it
# must say why on stderr and exit 1.
add_test(NAME ui.screenshot_bad_file_exits
  COMMAND $<TARGET_FILE:trajlab> --screenshot ${CMAKE_CURRENT_BINARY_DIR}/bad.png
          ${CMAKE_CURRENT_BINARY_DIR}/no-such-scenario.json)
set_tests_properties(ui.screenshot_bad_file_exits PROPERTIES LABELS ui
  TIMEOUT 120 WILL_FAIL TRUE ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# Regression: the window's options were read by QCommandLineParser: `--time nan` ended in an
# unexpected internal error, `--time abc` and `--time 1e400` in a screenshot (exit 0), an unknown
# option in exit 1. Each is a usage error: exit 2, the message and the usage, no screenshot.
function(trajlab_usage_error_test name expected)
  set(args "${ARGN}")
  add_test(NAME ui.usage_error_${name}
    COMMAND ${CMAKE_COMMAND} -DTRAJLAB=$<TARGET_FILE:trajlab>
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/usage-${name}.png "-DARGS=${args}"
            "-DEXPECTED=${expected}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_usage_error.cmake)
  set_tests_properties(ui.usage_error_${name} PROPERTIES LABELS ui
    TIMEOUT 120 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()
trajlab_usage_error_test(time_nan "--time nan: must be a finite number" --time nan)
trajlab_usage_error_test(time_abc "--time abc: expected a number" --time abc)
trajlab_usage_error_test(time_1e400
  "--time 1e400: the number is beyond the range of a double (±1.8e308)" --time 1e400)
trajlab_usage_error_test(unknown_option "unknown option --bogus" --bogus)
trajlab_usage_error_test(option_twice "--view is given twice (3d, then main): give it once"
  --view 3d --view main)

# The timeouts catch a hang and nothing else: these run whole windows (ui.gl: every 3D test in one
# process, software GL), and a machine loaded 5× over ran ui.gl_high_dpi past 120 s.
# OpenGL tests: not in the sanitizer tree (see the root CMakeLists.txt).
if(NOT TRAJLAB_SANITIZE)
  # OpenGL widget tests (the 3D view): QOpenGLWidget needs the xcb platform under Xvfb, one Xvfb at a
  # time (parallel `xvfb-run -a` races for a display).
  add_executable(ui_gl_tests gl_test_main.cpp mujoco_view_test.cpp robot_view_test.cpp)
  target_link_libraries(ui_gl_tests PRIVATE trajlab_window_fixture trajlab_ui QCustomPlotQt6::QCustomPlotQt6 trajlab_qt_test GTest::gtest trajlab_warnings)
  target_include_directories(ui_gl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  add_test(NAME ui.gl
    COMMAND xvfb-run -a -s "-screen 0 1280x800x24" $<TARGET_FILE:ui_gl_tests>)
  set_tests_properties(ui.gl PROPERTIES LABELS ui TIMEOUT 600 RESOURCE_LOCK xvfb ENVIRONMENT "QT_QPA_PLATFORM=xcb")

  # `trajlab --screenshot OUT --view 3d` writes the 3D view alone (OpenGL: under Xvfb).
  add_test(NAME ui.screenshot_3d
    COMMAND xvfb-run -a -s "-screen 0 1280x800x24"
            ${CMAKE_COMMAND} -DTRAJLAB=$<TARGET_FILE:trajlab> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/screenshot-3d.png
            "-DARGS=--view;3d;--time;1.5" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_screenshot.cmake)
  set_tests_properties(ui.screenshot_3d PROPERTIES LABELS ui
    TIMEOUT 300 RESOURCE_LOCK xvfb ENVIRONMENT "QT_QPA_PLATFORM=xcb")

  # The same at twice the pixels (high DPI): the viewport, the offscreen buffer and the image follow.
  add_test(NAME ui.gl_high_dpi
    COMMAND xvfb-run -a -s "-screen 0 2560x1600x24" $<TARGET_FILE:ui_gl_tests>
            --gtest_filter=-*FrameRate*)
  set_tests_properties(ui.gl_high_dpi PROPERTIES LABELS ui
    TIMEOUT 600 RESOURCE_LOCK xvfb ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_SCALE_FACTOR=2")

  # The window's long run (issue 12): scripted edits with the 3D view, memory and GL objects flat.
  # Both carry the label `long` (./trajlab.sh long-runs; the test command leaves them out): the
  # 100-edit one takes about 2 min here, over CI's budget for one test.
  add_executable(ui_long_run_tests gl_test_main.cpp window_long_run_test.cpp)
  target_link_libraries(ui_long_run_tests PRIVATE trajlab_window_fixture trajlab_ui QCustomPlotQt6::QCustomPlotQt6 trajlab_qt_test
                        GTest::gtest trajlab_warnings)
  target_include_directories(ui_long_run_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  add_test(NAME ui.gl_long_run_short
    COMMAND xvfb-run -a -s "-screen 0 1440x900x24" $<TARGET_FILE:ui_long_run_tests>
            --gtest_filter=*AHundredEdits*)
  set_tests_properties(ui.gl_long_run_short PROPERTIES
    TIMEOUT 600 LABELS "ui;long" RESOURCE_LOCK xvfb ENVIRONMENT "QT_QPA_PLATFORM=xcb")
  add_test(NAME ui.gl_long_run
    COMMAND xvfb-run -a -s "-screen 0 1440x900x24" $<TARGET_FILE:ui_long_run_tests>
            --gtest_filter=*AThousandEdits*)
  set_tests_properties(ui.gl_long_run PROPERTIES
    TIMEOUT 3600 LABELS "ui;long" RESOURCE_LOCK xvfb ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endif()
