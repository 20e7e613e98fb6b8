# seamster_body: body meshes (checks, frame, measurements, landmarks) and the collision distance
# field. Every .cpp here belongs to the module (the mannequin files are added by dropping them in).
file(GLOB body_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
seamster_module(NAME body
  SOURCES ${body_sources}
  PUBLIC_DEPS seamster::geometry
  PRIVATE_DEPS CGAL::CGAL)
