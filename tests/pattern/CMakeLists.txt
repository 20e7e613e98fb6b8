seamster_test(NAME test_pattern_edit SOURCES test_edit.cpp test_seam_pick.cpp DEPS seamster::pattern seamster::io LABELS unit)
