seamster_module(NAME io
  SOURCES atomic_file.cpp json_reader.cpp pattern_json.cpp pattern_migration.cpp
  PUBLIC_DEPS seamster::pattern
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
