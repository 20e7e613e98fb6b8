file(GLOB sim_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
seamster_test(NAME test_sim
  SOURCES ${sim_test_sources}
  DEPS seamster::sim seamster::mesh seamster::io seamster::assetio
  LABELS sim)
# test_self_collision_lists is white-box: it drives SelfCollision's kept candidate lists directly.
target_include_directories(test_sim PRIVATE ${PROJECT_SOURCE_DIR}/src/sim)
