seamster_test(NAME test_pattern SOURCES test_panel_geometry.cpp test_validation.cpp DEPS seamster::pattern LABELS unit)
seamster_test(NAME test_pattern_edit SOURCES test_edit.cpp test_seam_pick.cpp DEPS seamster::pattern seamster::io LABELS unit)
