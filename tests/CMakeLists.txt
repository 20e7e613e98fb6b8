# Unit tests mirror the module tree: tests/<module>/ holds the tests of src/<module>/.
include(GoogleTest)

# seamster_test(NAME <name> SOURCES <files...> DEPS <targets...> [LABELS ...])
# A GoogleTest executable; tests find fixtures through SEAMSTER_TEST_DATA (tests/data), the examples
# through SEAMSTER_PATTERNS (patterns/) and externally made data through SEAMSTER_SHARED_DATA.
function(seamster_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${T_NAME} PRIVATE
    SEAMSTER_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    SEAMSTER_PATTERNS="${PROJECT_SOURCE_DIR}/patterns"
    SEAMSTER_BODIES="${PROJECT_SOURCE_DIR}/bodies"
    SEAMSTER_SHARED_DATA="${SEAMSTER_SHARED_DATA}")
  seamster_warnings(${T_NAME})
  gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
endfunction()

foreach(dir core geometry pattern io mesh body blocks sim collar pucker render cli scenes)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
if(SEAMSTER_BUILD_APP AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
