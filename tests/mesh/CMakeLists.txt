seamster_test(NAME test_mesh
  SOURCES test_mesh_pattern.cpp test_shortest_path.cpp test_subdivision.cpp test_quality_smoothing.cpp test_cut_mesh.cpp
  DEPS seamster::mesh seamster::io
  LABELS mesh)
