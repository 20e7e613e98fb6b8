# Body import, measurement and the collision distance field: build time and error against the cell
# size, query rates of the grid against the exact AABB-tree query.
seamster_bench(NAME bench_body SOURCES ${PROJECT_SOURCE_DIR}/bench/bench_body.cpp
  DEPS seamster::body seamster::assetio)
