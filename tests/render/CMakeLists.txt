seamster_test(NAME test_render
  SOURCES test_camera.cpp test_garment_scene.cpp test_png_io.cpp test_render_scene.cpp
  DEPS seamster::render seamster::assetio seamster::io
  LABELS render)
add_test(NAME render_cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_cli.sh $<TARGET_FILE:seamster-cli> ${PROJECT_SOURCE_DIR}/patterns
          ${SEAMSTER_SHARED_DATA})
set_tests_properties(render_cli PROPERTIES LABELS "render;cli")
