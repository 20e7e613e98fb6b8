add_test(NAME cli_validate_all COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validate_all.sh $<TARGET_FILE:seamster-cli>)
set_tests_properties(cli_validate_all PROPERTIES LABELS cli)
add_test(NAME cli_usage COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/usage.sh $<TARGET_FILE:seamster-cli>)
set_tests_properties(cli_usage PROPERTIES LABELS cli)
# Debian's python3 is the one python3-jsonschema (scripts/install-deps.sh) installs into.
find_program(SEAMSTER_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SEAMSTER_PYTHON)
  add_test(NAME pattern_schema COMMAND ${SEAMSTER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_schema.py
           ${PROJECT_SOURCE_DIR}/resources/schema/pattern-v1.schema.json ${PROJECT_SOURCE_DIR}/patterns
           ${PROJECT_SOURCE_DIR}/tests/data/invalid)
  set_tests_properties(pattern_schema PROPERTIES LABELS cli)
endif()
add_test(NAME cli_sew_batch COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sew_batch.sh $<TARGET_FILE:seamster-cli>)
set_tests_properties(cli_sew_batch PROPERTIES LABELS cli)
