seamster_test(NAME test_geometry SOURCES test_bezier.cpp test_polygon.cpp DEPS seamster::geometry LABELS unit)
