# Cloth–cloth self-collision alone: one SelfCollision::resolve() on a stored state. White-box, so it sees the
# solver's private headers in src/sim.
seamster_bench(NAME bench_self_collision
  SOURCES ${PROJECT_SOURCE_DIR}/bench/bench_self_collision.cpp ${PROJECT_SOURCE_DIR}/bench/bench_sim_scene.h
  DEPS seamster::sim seamster::mesh seamster::io seamster::assetio)
target_include_directories(bench_self_collision PRIVATE ${PROJECT_SOURCE_DIR}/src/sim)
