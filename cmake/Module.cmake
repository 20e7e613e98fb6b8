# seamster_module(NAME <name> SOURCES <files...> [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Declares library target seamster_<name> for one module of the core. Public headers live in
# include/seamster/<name>/; third-party libraries that must stay inside .cpp files go in PRIVATE_DEPS.
function(seamster_module)
  cmake_parse_arguments(M "" "NAME" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target seamster_${M_NAME})
  add_library(${target} STATIC ${M_SOURCES})
  add_library(seamster::${M_NAME} ALIAS ${target})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(${target} PUBLIC ${M_PUBLIC_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  seamster_warnings(${target})
endfunction()
