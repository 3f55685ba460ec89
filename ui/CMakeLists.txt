# trajlab_ui: widgets, canvas, plots, panels. Calls core; no planning math here.
set(CMAKE_AUTOMOC ON)
add_library(trajlab_ui STATIC
  commands.cpp
  comparison_table.cpp
  dialogs.cpp
  main_window.cpp
  number_field.cpp
  method_text.cpp
  palette.cpp
  paper_table.cpp
  parameter_panel.cpp
  planning.cpp
  playback_keys.cpp
  plot_panel.cpp
  image_export.cpp
  project.cpp
  quick_start.cpp
  timeline.cpp
  tool_icons.cpp
  view_state.cpp
  workspace_canvas.cpp)
target_include_directories(trajlab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trajlab_ui
  PUBLIC trajlab_core Qt6::Widgets
  PRIVATE QCustomPlotQt6::QCustomPlotQt6 Qt6::PrintSupport Qt6::Svg trajlab_warnings)
