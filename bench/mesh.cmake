seamster_bench(NAME bench_mesh SOURCES ${PROJECT_SOURCE_DIR}/bench/bench_mesh.cpp DEPS seamster::mesh seamster::io)
