# trajlab_ui: widgets, canvas, plots, panels. Calls core; no planning math here.
# One folder per part of the window (see README.md); includes are relative to ui/
# ("canvas/workspace_canvas.h"), like core's.
set(CMAKE_AUTOMOC ON)
add_library(trajlab_ui STATIC
  window/dialogs.cpp
  window/main_window.cpp
  window/quick_start.cpp
  window/quick_start_dialog.cpp
  window/idle_memory_return.cpp
  window/recovery_offer.cpp
  project/commands.cpp
  project/drawing_import.cpp
  project/planning.cpp
  project/project.cpp
  project/examples.cpp
  project/claimed_copy.cpp
  project/recovery_copy.cpp
  project/recovery_keeper.cpp
  project/recovery_store.cpp
  canvas/tool_icons.cpp
  canvas/workspace_canvas.cpp
  points/knot_table_model.cpp
  points/path_edit.cpp
  points/path_points_model.cpp
  points/points_panel.cpp
  points/table_text.cpp
  plots/impulse_labels.cpp
  plots/plot_panel.cpp
  compare/comparison_model.cpp
  compare/comparison_table.cpp
  compare/cost_table_view.cpp
  compare/knots_needed_view.cpp
  compare/paper_table.cpp
  compare/ranking_chart.cpp
  compare/reason_delegate.cpp
  controller/controller_panel.cpp
  controller/controller_text.cpp
  controller/controller_worker.cpp
  controller/emulator_worker.cpp
  controller/link_form.cpp
  controller/stream_gauges.cpp
  controller/stream_plot.cpp
  explain/explanation_html.cpp
  explain/math_html.cpp
  explain/explanation_view.cpp
  lookahead/lookahead_strip.cpp
  parameters/number_field.cpp
  parameters/parameter_panel.cpp
  window/window_keys.cpp
  window/workspaces.cpp
  window/window_geometry.cpp
  timeline/timeline.cpp
  tour/tour_panel.cpp
  shared/background_job.cpp
  shared/display_units.cpp
  shared/image_export.cpp
  shared/method_text.cpp
  shared/cell_table_model.cpp
  shared/palette.cpp
  shared/sort_last_proxy.cpp
  sweep/sweep_heat_map.cpp
  sweep/sweep_job.cpp
  sweep/sweep_panel.cpp
  sweep/sweep_plot.cpp
  view3d/gl_support.cpp
  view3d/mujoco_view.cpp
  view3d/overlay_legend.cpp
  view3d/polyline_simplify.cpp
  view3d/robot_view.cpp
  view3d/scene_marks.cpp)
target_include_directories(trajlab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trajlab_ui
  PUBLIC trajlab_core trajlab_sim trajlab_transport Qt6::Widgets Qt6::OpenGLWidgets mujoco::mujoco
  PRIVATE QCustomPlotQt6::QCustomPlotQt6 Qt6::PrintSupport Qt6::Svg nlohmann_json::nlohmann_json
          trajlab_warnings)
