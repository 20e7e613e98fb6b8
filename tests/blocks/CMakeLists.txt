seamster_test(NAME test_blocks
  SOURCES test_skirt_block.cpp test_blocks_all.cpp test_bodice_sleeve.cpp test_trousers_block.cpp test_size_chart.cpp
  DEPS seamster::blocks seamster::io LABELS unit)
# The parametric mannequin lives in body/, but its tests sit beside the blocks drafted for it.
seamster_test(NAME test_mannequin SOURCES test_mannequin.cpp DEPS seamster::body LABELS unit)
