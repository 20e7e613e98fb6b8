# seamster_mesh: panel triangulation (CGAL, private), quality, smoothing, subdivision, shortest paths,
# cutting, and the meshing of a whole pattern with its seams resolved.
seamster_module(NAME mesh
  SOURCES boundary_sampling.cpp mesh_pattern.cpp mesh_quality.cpp smoothing.cpp triangulate_panel.cpp
  PUBLIC_DEPS seamster::pattern
  PRIVATE_DEPS CGAL::CGAL)
