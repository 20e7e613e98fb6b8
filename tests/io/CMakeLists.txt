seamster_test(NAME test_io SOURCES test_pattern_json.cpp test_invalid_files.cpp test_atomic_file.cpp test_garmentcode.cpp
              DEPS seamster::io nlohmann_json::nlohmann_json LABELS unit)
