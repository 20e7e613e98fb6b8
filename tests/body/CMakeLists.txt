seamster_test(NAME test_body
  SOURCES test_body_topology.cpp test_distance_field.cpp
  DEPS seamster::body seamster::assetio
  LABELS body)
seamster_test(NAME test_body_import
  SOURCES test_body_import.cpp
  DEPS seamster::assetio
  LABELS body io)
