seamster_test(NAME test_body
  SOURCES test_body_topology.cpp test_cross_section.cpp test_distance_field.cpp test_measure.cpp
  DEPS seamster::body seamster::assetio
  LABELS body)
seamster_test(NAME test_body_import
  SOURCES test_body_import.cpp test_measurements_json.cpp
  DEPS seamster::assetio
  LABELS body io)
