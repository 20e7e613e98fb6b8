# seamster_sim: the sewing solver (thesis §4). Stateless kernels, integrators, sewing, collisions, measures.
file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(sim_deps seamster::pattern)
foreach(module mesh body)
  if(TARGET seamster_${module})
    list(APPEND sim_deps seamster_${module})
  endif()
endforeach()
seamster_module(NAME sim
  SOURCES ${sim_sources}
  PUBLIC_DEPS ${sim_deps}
  PRIVATE_DEPS Threads::Threads CGAL::CGAL)
