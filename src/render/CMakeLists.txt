# seamster_render: the headless software rasteriser behind `seamster-cli render` (docs/rendering.md).
# libpng stays inside png_io.cpp.
find_package(PNG REQUIRED)
seamster_module(NAME render
  SOURCES camera.cpp garment_scene.cpp lines.cpp palette.cpp png_io.cpp rasterise.cpp render_scene.cpp shading.cpp
  PUBLIC_DEPS seamster::mesh
  PRIVATE_DEPS seamster::io PNG::PNG)
