seamster_module(NAME core
  SOURCES diagnostics.cpp
  PUBLIC_DEPS Eigen3::Eigen)
