# What every program's main relies on: the last resort (common/last_resort.h), the GUI's on
# Qt's notify path (app/last_resort_application.*), and the window's command line
# (app/window_options.*).
add_executable(app_tests last_resort_test.cpp last_resort_application_test.cpp
               window_options_test.cpp ${PROJECT_SOURCE_DIR}/app/last_resort_application.cpp
               ${PROJECT_SOURCE_DIR}/app/window_options.cpp)
target_include_directories(app_tests PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(app_tests PRIVATE trajlab_args trajlab_core Qt6::Widgets GTest::gtest
                      GTest::gtest_main trajlab_warnings)
gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 60 LABELS app ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
