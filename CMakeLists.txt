cmake_minimum_required(VERSION 3.25)
project(Seamster VERSION 0.1.0 LANGUAGES CXX)

# Seamster: garment CAD after "Virtual Garment Sewing" (Liang Ma, 2006).
# Each module under src/ is its own library target linking only what ARCHITECTURE.md allows it to use.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

set(SEAMSTER_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
option(SEAMSTER_BUILD_TESTS "Build the test suite" ${SEAMSTER_TOP_LEVEL})
option(SEAMSTER_BUILD_BENCH "Build the benchmarks" ${SEAMSTER_TOP_LEVEL})
option(SEAMSTER_BUILD_APP "Build the Qt desktop application" ON)
option(SEAMSTER_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(SEAMSTER_SANITIZE_ADDRESS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SEAMSTER_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Ccache)
include(Warnings)
include(Sanitizers)
include(Dependencies)
include(Module)

# Where the shared, externally made test data lives (bodies, GarmentCode patterns); never copied here.
set(SEAMSTER_SHARED_DATA "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH "Shared test data folder")

add_subdirectory(src)

if(SEAMSTER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SEAMSTER_BUILD_BENCH)
  add_subdirectory(bench)
endif()
