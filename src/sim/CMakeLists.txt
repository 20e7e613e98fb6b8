# seamster_sim: the sewing solver (thesis §4). Stateless kernels, integrators, sewing, collisions, measures.
file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
seamster_module(NAME sim
  SOURCES ${sim_sources}
  PUBLIC_DEPS seamster::pattern seamster::mesh seamster::body
  PRIVATE_DEPS Threads::Threads CGAL::CGAL)
