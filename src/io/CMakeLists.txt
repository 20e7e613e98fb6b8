# seamster_io: the pattern document's own JSON format (no heavy dependencies).
seamster_module(NAME io
  SOURCES atomic_file.cpp garmentcode.cpp json_reader.cpp pattern_json.cpp pattern_migration.cpp
  PUBLIC_DEPS seamster::pattern
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

# seamster_assetio: meshes in and out through assimp (body import, garment export), one concept per file
# in assets/. assimp stays inside these .cpp files.
file(GLOB asset_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/assets/*.cpp)
if(asset_sources)
  set(asset_deps seamster::io)
  foreach(module mesh body sim)
    if(TARGET seamster_${module})
      list(APPEND asset_deps seamster_${module})
    endif()
  endforeach()
  seamster_module(NAME assetio
    SOURCES ${asset_sources}
    PUBLIC_DEPS ${asset_deps}
    PRIVATE_DEPS assimp::assimp nlohmann_json::nlohmann_json)
endif()
