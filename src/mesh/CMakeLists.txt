# seamster_mesh: panel triangulation (CGAL, private), quality, smoothing, subdivision, shortest paths,
# cutting, and the meshing of a whole pattern with its seams resolved.
seamster_module(NAME mesh
  SOURCES boundary_sampling.cpp cut_mesh.cpp edge_flips.cpp mesh_pattern.cpp mesh_quality.cpp mesh_report.cpp shortest_path.cpp
          smoothing.cpp
          subdivision.cpp triangulate_panel.cpp
  PUBLIC_DEPS seamster::pattern
  PRIVATE_DEPS CGAL::CGAL)
