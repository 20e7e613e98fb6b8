seamster_module(NAME geometry
  SOURCES bezier.cpp polygon.cpp
  PUBLIC_DEPS seamster::core)
