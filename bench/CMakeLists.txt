# Benchmarks (Google Benchmark): speed lives here, never in tests. Each bench_<module>.cpp is one executable.
function(seamster_bench)
  cmake_parse_arguments(B "" "NAME" "SOURCES;DEPS" ${ARGN})
  add_executable(${B_NAME} ${B_SOURCES})
  target_link_libraries(${B_NAME} PRIVATE ${B_DEPS} benchmark::benchmark)
  target_compile_definitions(${B_NAME} PRIVATE
    SEAMSTER_PATTERNS="${PROJECT_SOURCE_DIR}/patterns"
    SEAMSTER_BODIES="${PROJECT_SOURCE_DIR}/bodies"
    SEAMSTER_SHARED_DATA="${SEAMSTER_SHARED_DATA}")
  seamster_warnings(${B_NAME})
endfunction()

file(GLOB bench_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(list ${bench_lists})
  include(${list})
endforeach()
