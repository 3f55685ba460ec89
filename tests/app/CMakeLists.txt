# What every program's main relies on: the last resort (common/last_resort.h), and the GUI's on
# Qt's notify path (app/last_resort_application.*).
add_executable(app_tests last_resort_test.cpp last_resort_application_test.cpp
               ${PROJECT_SOURCE_DIR}/app/last_resort_application.cpp)
target_include_directories(app_tests PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(app_tests PRIVATE trajlab_core Qt6::Widgets GTest::gtest GTest::gtest_main
                      trajlab_warnings)
gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 60 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
