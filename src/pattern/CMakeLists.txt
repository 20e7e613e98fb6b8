seamster_module(NAME pattern
  SOURCES document.cpp edit.cpp panel_geometry.cpp seam_pick.cpp validation.cpp
  PUBLIC_DEPS seamster::geometry)
