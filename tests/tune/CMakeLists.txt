trajlab_gtest(tune_tests metric_path_test.cpp sweep_test.cpp optimize_test.cpp tune_cli_test.cpp
             knots_needed_test.cpp sweep_plot_cli_test.cpp)
target_link_libraries(tune_tests PRIVATE trajlab_cli nlohmann_json::nlohmann_json)
# A one-key sweep's table and CSV as they were before two-key sweeps (golden/).
target_compile_definitions(tune_tests PRIVATE
                           TRAJLAB_TUNE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")

# Without --plot, trajlab-cli sweep makes no QApplication: it runs where no display can be opened
# (the xcb platform asked for, no DISPLAY).
add_test(NAME cli.sweep_without_display
  COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY QT_QPA_PLATFORM=xcb
          $<TARGET_FILE:trajlab-cli> sweep ${TRAJLAB_RESOURCE_DIR}/scenarios/paper-fig6.json
          --param knots.s --from 1 --to 2 --steps 2 --methods lspb)
set_tests_properties(cli.sweep_without_display PROPERTIES TIMEOUT 60 LABELS tune)
