seamster_module(NAME pattern
  SOURCES document.cpp panel_geometry.cpp validation.cpp
  PUBLIC_DEPS seamster::geometry)
