seamster_test(NAME test_mesh
  SOURCES test_mesh_pattern.cpp test_mesh_hard_cases.cpp test_shortest_path.cpp test_subdivision.cpp
          test_quality_smoothing.cpp test_cut_mesh.cpp test_mesh_garmentcode.cpp
  DEPS seamster::mesh seamster::io
  LABELS mesh)

# Export goes through assimp (seamster_assetio); the test reads the files back with assimp itself.
if(TARGET seamster_assetio)
  seamster_test(NAME test_garment_export
    SOURCES test_garment_export.cpp
    DEPS seamster::mesh seamster::assetio assimp::assimp
    LABELS mesh io)
endif()

if(TARGET seamster-cli)
  add_test(NAME cli_mesh COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_mesh.sh $<TARGET_FILE:seamster-cli>
           ${PROJECT_SOURCE_DIR}/patterns ${PROJECT_SOURCE_DIR}/tests/data/invalid)
  set_tests_properties(cli_mesh PROPERTIES LABELS "mesh;cli")
endif()
