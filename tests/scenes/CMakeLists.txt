# Scene tests: the thesis's scenes (§4.5) from patterns/scenes/, meshed coarsely, sewn and measured.
file(GLOB scene_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
seamster_test(NAME test_scenes
  SOURCES ${scene_test_sources}
  DEPS seamster::sim seamster::mesh seamster::io seamster::assetio
  LABELS scenes)
