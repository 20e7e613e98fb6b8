# The solver's benchmarks: the ten-panel skirt for 1000 frames (speed), and the speed-against-error sweep
# (bench_sim_pareto, a plain program writing CSV; bench/sim_pareto.gp plots it).
seamster_bench(NAME bench_sim SOURCES ${PROJECT_SOURCE_DIR}/bench/bench_sim.cpp ${PROJECT_SOURCE_DIR}/bench/bench_sim_scene.h
  DEPS seamster::sim seamster::mesh seamster::io seamster::assetio)
seamster_bench(NAME bench_sim_pareto SOURCES ${PROJECT_SOURCE_DIR}/bench/bench_sim_pareto.cpp ${PROJECT_SOURCE_DIR}/bench/bench_sim_scene.h
  DEPS seamster::sim seamster::mesh seamster::io seamster::assetio)
