# Modules in dependency order (ARCHITECTURE.md rule 1). A module links only what it may use, so a
# wrong include fails to build.
foreach(module core geometry pattern mesh body blocks sim collar pucker io render cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
if(SEAMSTER_BUILD_APP AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
