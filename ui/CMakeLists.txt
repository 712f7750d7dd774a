# strutt_ui: Qt widgets and rendering on top of strutt_core (the stability chart renderer, its
# PNG/SVG export and the interactive chart view) and the GUI's parts (chart job runner on
# QtConcurrent, scene editor, main window). AUTOMOC on this target only.

find_package(Qt6 6.4 REQUIRED COMPONENTS Concurrent Charts)

add_library(strutt_ui
  src/editor/field_guard.cpp
  src/editor/scene_editor.cpp
  src/editor/scene_editor_fields.cpp
  src/editor/scene_editor_geometry.cpp
  src/jobs/qt_concurrent_executor.cpp
  src/plots/chart_ticks.cpp
  src/plots/color_bar_item.cpp
  src/plots/decimate.cpp
  src/plots/heat_map_item.cpp
  src/plots/plot_axis.cpp
  src/plots/plot_bars.cpp
  src/plots/plot_chart.cpp
  src/plots/contact_shading_item.cpp
  src/plots/campbell_marks_item.cpp
  src/plots/plot_stack.cpp
  src/plots/plot_data.cpp
  src/plots/plot_panels.cpp
  src/plots/plot_render.cpp
  src/plots/plot_style.cpp
  src/plots/plot_view.cpp
  src/plots/export_dialog.cpp
  src/plots/exportable_view.cpp
  src/plots/line_plot.cpp
  src/stability/chart_axis_panel.cpp
  src/stability/chart_color_scale.cpp
  src/stability/chart_defaults.cpp
  src/stability/chart_export.cpp
  src/stability/chart_job_runner.cpp
  src/stability/chart_layout.cpp
  src/stability/stability_chart_renderer.cpp
  src/stability/stability_chart_view.cpp
  src/stability/stability_plot.cpp
  src/stability/stability_tab.cpp
  src/stability/tongue_overlays.cpp
  src/views/accuracy_view.cpp
  src/views/mesh_view.cpp
  src/views/mesh_view_gears.cpp
  src/views/modes_view.cpp
  src/views/response_view.cpp
  src/views/study_view.cpp
  src/views/study_view_plot.cpp
  src/views/sweep_view.cpp
  src/window/help_dialogs.cpp
  src/window/main_window.cpp
  src/window/main_window_chart.cpp
  src/window/main_window_export.cpp
  src/window/main_window_readout.cpp
  src/window/result_views.cpp
  src/window/session.cpp
  # Listed so that AUTOMOC finds the Q_OBJECT headers outside src/.
  include/strutt/ui/editor/scene_editor.h
  include/strutt/ui/plots/export_dialog.h
  include/strutt/ui/plots/plot_view.h
  include/strutt/ui/stability/chart_axis_panel.h
  include/strutt/ui/stability/chart_job_runner.h
  include/strutt/ui/stability/stability_chart_view.h
  include/strutt/ui/stability/stability_tab.h
  include/strutt/ui/views/accuracy_view.h
  include/strutt/ui/views/mesh_view.h
  include/strutt/ui/views/modes_view.h
  include/strutt/ui/views/response_view.h
  include/strutt/ui/views/study_view.h
  include/strutt/ui/views/sweep_view.h
  include/strutt/ui/window/main_window.h
  include/strutt/ui/window/result_views.h)
add_library(strutt::ui ALIAS strutt_ui)
set_target_properties(strutt_ui PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
# CMake 3.25 + Ninja does not rerun AUTOMOC in an existing build dir when a Q_OBJECT header is
# added to the list above (its depfile only knows the old inputs): rerun it when this file changes.
set_property(TARGET strutt_ui APPEND PROPERTY AUTOGEN_TARGET_DEPENDS ${CMAKE_CURRENT_LIST_FILE})
target_include_directories(strutt_ui
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(strutt_ui
  PUBLIC strutt::core Qt6::Widgets Qt6::Charts Qt6::Svg
  PRIVATE Qt6::Concurrent strutt_warnings)
target_compile_features(strutt_ui PUBLIC cxx_std_20)
# The Help menu: the version, and the source tree's docs/ as the last place to look for them.
target_compile_definitions(strutt_ui PRIVATE STRUTT_VERSION="${PROJECT_VERSION}"
                                             STRUTT_SOURCE_DOC_DIR="${PROJECT_SOURCE_DIR}/docs")
