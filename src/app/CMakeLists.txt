# seamster: the Qt 6 desktop application. Everything but main() is in seamster_app_lib so the app tests
# (tests/app) drive the very same window, view and document session. Qt appears nowhere else.
set(app_sources
  document_session.cpp edit_command.cpp hit_test.cpp edit_script.cpp recovery_store.cpp snapping.cpp
  view_transform.cpp pattern_painter.cpp pattern_view.cpp
  select_tool.cpp draw_panel_tool.cpp seam_tool.cpp dart_tool.cpp internal_line_tool.cpp
  properties_dock.cpp seams_dock.cpp log_dock.cpp mesh_preview.cpp measurements_dock.cpp main_window.cpp
  garment_view_3d.cpp sewing_scene.cpp sewing_controller.cpp sewing_dock.cpp plots_dock.cpp
  strain_map.cpp ray_pick.cpp scene_renderer.cpp body_dock.cpp surface_path.cpp
  placement_fit.cpp arrange_around_body.cpp draped_garment.cpp)
list(TRANSFORM app_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)

add_library(seamster_app_lib STATIC ${app_sources})
set_target_properties(seamster_app_lib PROPERTIES AUTOMOC ON)
target_include_directories(seamster_app_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(seamster_app_lib PUBLIC SEAMSTER_EXAMPLE_PATTERNS="${PROJECT_SOURCE_DIR}/patterns"
  SEAMSTER_VERSION="${PROJECT_VERSION}" SEAMSTER_APP_BODIES="${PROJECT_SOURCE_DIR}/bodies")
target_link_libraries(seamster_app_lib PUBLIC seamster::io seamster::pattern seamster::mesh seamster::blocks seamster::body seamster::sim seamster::assetio
  Qt6::Widgets Qt6::OpenGLWidgets Qt6::Charts Threads::Threads)
seamster_warnings(seamster_app_lib)

add_executable(seamster main.cpp)
set_target_properties(seamster PROPERTIES AUTOMOC ON)
target_link_libraries(seamster PRIVATE seamster_app_lib)
seamster_warnings(seamster)
