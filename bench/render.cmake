seamster_bench(NAME bench_render SOURCES ${PROJECT_SOURCE_DIR}/bench/bench_render.cpp
               DEPS seamster::render seamster::assetio)
