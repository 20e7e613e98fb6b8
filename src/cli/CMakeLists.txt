# seamster-cli: one cmd_<name>.cpp per subcommand, listed in main.cpp.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(seamster-cli ${cli_sources})
target_compile_definitions(seamster-cli PRIVATE SEAMSTER_VERSION="${PROJECT_VERSION}"
  SEAMSTER_BODIES="${PROJECT_SOURCE_DIR}/bodies")
foreach(module io assetio pattern mesh body blocks sim collar pucker render)
  if(TARGET seamster_${module})
    target_link_libraries(seamster-cli PRIVATE seamster_${module})
  endif()
endforeach()
target_link_libraries(seamster-cli PRIVATE nlohmann_json::nlohmann_json)
seamster_warnings(seamster-cli)
