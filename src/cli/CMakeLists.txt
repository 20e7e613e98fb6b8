add_executable(seamster-cli main.cpp args.cpp cmd_validate.cpp cmd_info.cpp)
target_compile_definitions(seamster-cli PRIVATE SEAMSTER_VERSION="${PROJECT_VERSION}")
target_link_libraries(seamster-cli PRIVATE seamster::io seamster::pattern)
seamster_warnings(seamster-cli)
