seamster_test(NAME test_mesh
  SOURCES test_mesh_pattern.cpp
  DEPS seamster::mesh seamster::io
  LABELS mesh)
